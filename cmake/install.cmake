# The installed package: `cmake --install build --prefix P` puts
#   P/include/rmdf/<layer>/*.hpp            the headers of every library layer
#   P/lib/librmdf_*.a                       the libraries
#   P/lib/cmake/rmdf/rmdfConfig.cmake       find_package(rmdf CONFIG): rmdf::numeric, rmdf::input,
#                                           rmdf::exact, rmdf::verify, rmdf::proofs, ..., rmdf::api
#   P/lib/pkgconfig/rmdf.pc                 pkg-config --cflags --libs rmdf
#   P/bin/rmdf                              the command
include(CMakePackageConfigHelpers)
set(RMDF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rmdf)

set(RMDF_LAYERS platform numeric input exact verify exact_core proofs io reports campaign api cli)
foreach(dir ${RMDF_LAYERS})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
endforeach()
list(TRANSFORM RMDF_LAYERS PREPEND rmdf_ OUTPUT_VARIABLE RMDF_LAYER_TARGETS)
install(TARGETS ${RMDF_LAYER_TARGETS} EXPORT rmdfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rmdf rmdf-verify RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT rmdfTargets NAMESPACE rmdf:: DESTINATION ${RMDF_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/cmake/FindMPFI.cmake ${PROJECT_SOURCE_DIR}/cmake/FindNettle.cmake DESTINATION ${RMDF_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rmdfConfig.cmake.in ${PROJECT_BINARY_DIR}/rmdfConfig.cmake
  INSTALL_DESTINATION ${RMDF_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rmdfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rmdfConfig.cmake ${PROJECT_BINARY_DIR}/rmdfConfigVersion.cmake DESTINATION ${RMDF_CMAKE_DIR})

# pkg-config: every library, in link order, and what they need
configure_file(${PROJECT_SOURCE_DIR}/cmake/rmdf.pc.in ${PROJECT_BINARY_DIR}/rmdf.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rmdf.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
