# Every bench/*_bench.cpp becomes its own Google Benchmark program, bench_<name>.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  add_executable(bench_${name} ${source})
  target_link_libraries(bench_${name} PRIVATE sfrdem_scenarios sfrdem_sfr benchmark::benchmark sfrdem_options)
endforeach()
