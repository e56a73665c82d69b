find_package(urdfdom REQUIRED)
# urdfdom parses with TinyXML (its own dependency): the SRDF reader uses it too.
find_path(JETDDP_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(JETDDP_TINYXML_LIBRARY tinyxml REQUIRED)
add_library(jetddp_models STATIC
  satellite_urdf.cpp
  kinematic_tree_urdf.cpp
  srdf_group.cpp
  urdf_reading.cpp)
target_include_directories(jetddp_models PRIVATE ${JETDDP_TINYXML_INCLUDE_DIR})
target_link_libraries(jetddp_models PUBLIC jetddp_core jetddp_autodiff urdfdom::urdfdom_model
  PRIVATE ${JETDDP_TINYXML_LIBRARY} jetddp_warnings)
