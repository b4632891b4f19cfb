# What each installed part needs, read from the targets themselves (so the
# package config cannot go stale): the hbird parts it links and the outside
# packages behind every other target it links. hbirdConfig.cmake.in turns the
# table into components: find_package(hbird COMPONENTS laws) finds only what
# hbird::laws and the parts below it need. A static library's PRIVATE links
# count too: a consumer links them.

# Outside target -> the package the config finds for it ("pkg:VAR" is a
# pkg-config module set, found as pkg_check_modules(VAR ...)).
set(HBIRD_PACKAGE_OF_fmt::fmt fmt)
set(HBIRD_PACKAGE_OF_OpenSSL::Crypto OpenSSL)
set(HBIRD_PACKAGE_OF_Eigen3::Eigen Eigen3)
set(HBIRD_PACKAGE_OF_yaml-cpp yaml-cpp)
set(HBIRD_PACKAGE_OF_mujoco::mujoco mujoco)
set(HBIRD_PACKAGE_OF_nlohmann_json::nlohmann_json nlohmann_json)
set(HBIRD_PACKAGE_OF_NLopt::nlopt NLopt)
set(HBIRD_PACKAGE_OF_Threads::Threads Threads)
set(HBIRD_PACKAGE_OF_PkgConfig::OSMESA pkg:OSMESA)
set(HBIRD_PACKAGE_OF_PkgConfig::FFMPEG pkg:FFMPEG)
set(HBIRD_PACKAGE_OF_PkgConfig::MATIO pkg:MATIO)

# Sets `out` to CMake code: _hbird_parts (dependency order) and, per part P,
# _hbird_P_parts and _hbird_P_packages.
function(hbird_part_dependency_table out)
  get_property(parts GLOBAL PROPERTY HBIRD_PARTS)
  set(table "set(_hbird_parts ${parts})\n")
  foreach(part IN LISTS parts)
    get_target_property(links hbird_${part} LINK_LIBRARIES)
    if(NOT links)
      set(links "")
    endif()
    set(part_links "")
    set(packages "")
    foreach(link IN LISTS links)
      # pkg_check_modules' targets are visible only in their part's
      # directory: known by name, not by if(TARGET).
      if(link MATCHES "^\\$<BUILD_INTERFACE:")
        # Header-only and compiled in (CLI11 for the commands): nothing
        # for a consumer of the installed library to find.
      elseif(link MATCHES "^hbird_(.+)$" AND TARGET ${link})
        list(APPEND part_links ${CMAKE_MATCH_1})
      elseif(DEFINED HBIRD_PACKAGE_OF_${link})
        list(APPEND packages ${HBIRD_PACKAGE_OF_${link}})
      elseif(TARGET ${link} OR link MATCHES "::")
        message(FATAL_ERROR "hbird_${part} links ${link}: name its package "
                "in cmake/hbird_part_dependencies.cmake and find it in "
                "cmake/hbirdConfig.cmake.in")
      endif()  # a plain system library (dl): nothing to find
    endforeach()
    list(REMOVE_DUPLICATES part_links)
    list(REMOVE_DUPLICATES packages)
    string(APPEND table "set(_hbird_${part}_parts ${part_links})\n"
                        "set(_hbird_${part}_packages ${packages})\n")
  endforeach()
  set(${out} "${table}" PARENT_SCOPE)
endfunction()
