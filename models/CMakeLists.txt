find_package(urdfdom REQUIRED)
add_library(jetddp_models STATIC
  satellite_urdf.cpp)
target_link_libraries(jetddp_models PUBLIC jetddp_core jetddp_autodiff urdfdom::urdfdom_model
  PRIVATE jetddp_warnings)
