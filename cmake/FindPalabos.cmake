# FindPalabos: locate an installed (pre-built) Palabos; the project never compiles Palabos' sources.
#
# Looks first in Palabos_ROOT (-DPalabos_ROOT=<prefix>, with <prefix>/include[/palabos] and <prefix>/lib),
# then where Debian's libplb-dev installs it (/usr/include/palabos, libplb.so, libtinyxml).
# Defines the imported target Palabos::Palabos. Its headers are SYSTEM includes: Palabos 1.5 is full of
# deprecated auto_ptr and unused variables that would hide our own warnings.
#
# Palabos 1.5's quirks under g++ 12 are dealt with in palabos-ibm/fluid/Palabos.h (the single place where
# the library's headers are included); see the comment there.
include(FindPackageHandleStandardArgs)

find_path(Palabos_INCLUDE_DIR NAMES palabos3D.h
          HINTS ${Palabos_ROOT} ENV Palabos_ROOT PATH_SUFFIXES include/palabos include palabos src)
find_library(Palabos_LIBRARY NAMES plb palabos HINTS ${Palabos_ROOT} ENV Palabos_ROOT PATH_SUFFIXES lib lib64 build)
find_path(Palabos_TINYXML_INCLUDE_DIR NAMES tinyxml.h
          HINTS ${Palabos_ROOT} ENV Palabos_ROOT PATH_SUFFIXES include include/tinyxml externalLibraries/tinyxml)
find_library(Palabos_TINYXML_LIBRARY NAMES tinyxml HINTS ${Palabos_ROOT} ENV Palabos_ROOT PATH_SUFFIXES lib lib64)

find_package_handle_standard_args(Palabos REQUIRED_VARS Palabos_LIBRARY Palabos_INCLUDE_DIR
                                  Palabos_TINYXML_LIBRARY Palabos_TINYXML_INCLUDE_DIR)

if(Palabos_FOUND AND NOT TARGET Palabos::Palabos)
  add_library(Palabos::Palabos UNKNOWN IMPORTED)
  set_target_properties(Palabos::Palabos PROPERTIES
    IMPORTED_LOCATION "${Palabos_LIBRARY}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${Palabos_INCLUDE_DIR};${Palabos_TINYXML_INCLUDE_DIR}"
    INTERFACE_INCLUDE_DIRECTORIES "${Palabos_INCLUDE_DIR};${Palabos_TINYXML_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "PLB_MPI_PARALLEL;PLB_USE_POSIX"
    INTERFACE_LINK_LIBRARIES "${Palabos_TINYXML_LIBRARY}")
  mark_as_advanced(Palabos_INCLUDE_DIR Palabos_LIBRARY Palabos_TINYXML_INCLUDE_DIR Palabos_TINYXML_LIBRARY)
endif()
