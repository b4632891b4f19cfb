# plots: PNG plots of a run or a sweep, drawn by gnuplot from data files.
add_library(hbird_plots STATIC
  comparison_plot.cc
  gnuplot.cc
  plots.cc
  png_check.cc
  robustness_plot.cc
)
target_link_libraries(hbird_plots PUBLIC hbird_output)
target_compile_options(hbird_plots PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::plots (hbirdConfig.cmake), headers under include/hbird/plots.
hbird_install_part(plots HEADERS
  comparison_plot.h
  gnuplot.h
  plots.h
  robustness_plot.h
)
