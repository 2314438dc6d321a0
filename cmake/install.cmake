# The installed package (issue 12): `cmake --install build --prefix P` puts
#   P/include/rmdf/*.hpp                    the headers of numeric/, exact/, proofs/, reports/, api/
#   P/lib/librmdf_*.a                       the libraries
#   P/lib/cmake/rmdf/rmdfConfig.cmake       find_package(rmdf CONFIG): rmdf::core, rmdf::exact_core,
#                                           rmdf::proofs, rmdf::verify, rmdf::reports, rmdf::api
#   P/lib/pkgconfig/rmdf.pc                 pkg-config --cflags --libs rmdf
#   P/bin/rmdf                              the command
include(CMakePackageConfigHelpers)
set(RMDF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rmdf)

foreach(dir numeric exact proofs reports api)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/rmdf/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rmdf FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS rmdf_core rmdf_exact_core rmdf_proofs rmdf_verify rmdf_reports rmdf_api EXPORT rmdfTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rmdf RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT rmdfTargets NAMESPACE rmdf:: DESTINATION ${RMDF_CMAKE_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/cmake/FindMPFI.cmake DESTINATION ${RMDF_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rmdfConfig.cmake.in ${PROJECT_BINARY_DIR}/rmdfConfig.cmake
  INSTALL_DESTINATION ${RMDF_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rmdfConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rmdfConfig.cmake ${PROJECT_BINARY_DIR}/rmdfConfigVersion.cmake DESTINATION ${RMDF_CMAKE_DIR})

# pkg-config: every library, in link order, and what they need
configure_file(${PROJECT_SOURCE_DIR}/cmake/rmdf.pc.in ${PROJECT_BINARY_DIR}/rmdf.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rmdf.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
