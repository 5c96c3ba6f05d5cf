foreach(test aggregation compare compare_output gate_rules html_report junit leaderboard markdown_html plots replay_data
             replay_frames
             replay_geometry results_dir results_golden results_json summary_trace)
  locobench_test(${test}_test.cc LIBS locobench_reports)
endforeach()
# The replay data test inflates what the page inflates.
find_package(ZLIB REQUIRED)
target_link_libraries(reports_replay_data_test PRIVATE ZLIB::ZLIB)
# The plot tests count pixels of a colour in a region of the PNGs they draw.
target_link_libraries(reports_plots_test PRIVATE opencv_core opencv_imgcodecs)
target_include_directories(reports_plots_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
