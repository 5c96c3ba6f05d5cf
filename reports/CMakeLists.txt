# locobench_reports: the results directory (results.json read/write, summary.md, gzip trace CSVs, PNG plots,
# report.html with its deflated replay data).
# Depends on metrics types only; never on Bullet, sim or terrains (design.md "Rooms").
locobench_room_needs(metrics)
find_package(ZLIB REQUIRED)
file(GLOB reports_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(locobench_reports ${reports_sources})
target_link_libraries(locobench_reports PUBLIC locobench_metrics nlohmann_json::nlohmann_json
                      PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio ZLIB::ZLIB)
target_include_directories(locobench_reports SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
