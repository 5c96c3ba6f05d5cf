# Pure terrain generators: (params, difficulty, seed) -> Heightfield. No Bullet here (sim/ adapts the Heightfield).
# OpenCV is used for PNG export only and stays PRIVATE.
locobench_room_needs(common)
file(GLOB terrains_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_terrains ${terrains_sources})
target_link_libraries(locobench_terrains PUBLIC locobench_common Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(locobench_terrains SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
