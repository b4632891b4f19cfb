# matfile: a run or sweep directory as a MATLAB/Octave .mat file (libmatio),
# read from the directory's files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
add_library(hbird_matfile STATIC
  mat_json.cc
  mat_variable.cc
  run_mat.cc
  sweep_mat.cc
)
# zlib (-lz, which libmatio itself links): the written file's compressed
# elements are checked whole, as libmatio does not report a failed write. A
# plain library name, so the installed package needs no find_dependency.
target_link_libraries(hbird_matfile PUBLIC hbird_report hbird_output
                      PkgConfig::MATIO PRIVATE z)
target_compile_options(hbird_matfile PRIVATE ${HBIRD_WARNINGS})


# Installed as hbird::matfile (hbirdConfig.cmake).
hbird_install_part(matfile HEADERS
  mat_json.h
  mat_variable.h
  run_mat.h
  sweep_mat.h
)
