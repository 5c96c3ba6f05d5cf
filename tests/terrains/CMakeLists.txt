foreach(test heightfield height_scan obstacles png_export random_uniform room_boundaries slopes stairs step_geometry terrain_registry tile_grid)
  locobench_test(${test}_test.cc LIBS locobench_terrains)
endforeach()
