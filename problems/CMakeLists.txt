add_library(jetddp_problems INTERFACE)
target_link_libraries(jetddp_problems INTERFACE jetddp_models jetddp_costs)
# Where the program looks for ../shared/reference when run from outside the source tree.
target_compile_definitions(jetddp_problems INTERFACE JETDDP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
