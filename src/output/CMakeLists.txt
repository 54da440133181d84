# What a person looks at: snapshots (cairo), VTK files for ParaView, gnuplot figures, progress.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(drumdem_output
  atomic_output.cpp
  frame_check.cpp
  snapshot_png.cpp
  vtk_writer.cpp
  csv_columns.cpp
  gnuplot_runner.cpp
  timeseries_plot.cpp
  loglog_plot.cpp
  progress.cpp
)
target_include_directories(drumdem_output PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drumdem_output PUBLIC PkgConfig::CAIRO PRIVATE drumdem_warnings)
