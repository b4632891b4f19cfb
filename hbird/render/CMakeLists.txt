# render: off-screen (OSMesa) frames of recorded trials and their H.264
# encoding (FFmpeg). Only the command line links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET
                  libavcodec libavformat libavutil libswscale)
add_library(hbird_render STATIC
  inset_plots.cc
  offscreen_context.cc
  pane_layout.cc
  plot_lines.cc
  png_image.cc
  render_model.cc
  trial_renderer.cc
  trial_video.cc
  video_encoder.cc
)
target_link_libraries(hbird_render PUBLIC hbird_plant hbird_output PkgConfig::OSMESA
                      PkgConfig::FFMPEG Threads::Threads)
target_compile_options(hbird_render PRIVATE ${HBIRD_WARNINGS})

# Installed as hbird::render (hbirdConfig.cmake), headers under include/hbird/render.
hbird_install_part(render HEADERS
  inset_plots.h
  offscreen_context.h
  pane_layout.h
  png_image.h
  render_model.h
  trial_renderer.h
  trial_video.h
  video_encoder.h
)
