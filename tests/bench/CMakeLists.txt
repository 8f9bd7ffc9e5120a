# Benchmarks (Google Benchmark): each bench_*.cpp is its own executable in
# build/bench; they report times and ratios against in-process baselines.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE nadir_analysis nadir_sim nadir_tracking nadir_test_support benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE NADIR_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
# The thesis' analysis loops, the baseline of bench_analysis; and the site
# choice before its segment index, which test_terrain also compares with.
target_sources(bench_analysis PRIVATE thesis_analysis.cpp ../terrain/brute_force_site.cpp)
# The cold benchmarks run the real binary in fresh processes.
foreach(b bench_analysis bench_cloud_io)
  add_dependencies(${b} nadir-cli)
endforeach()
target_link_libraries(bench_replay PRIVATE nadir_replay)
