# Finds every third-party dependency (all from Debian 12 packages; scripts/setup-debian.sh installs them).
find_package(Threads REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenImageIO REQUIRED)
# OpenVDB (volume export) ships its find module, not a config file; it needs Boost.Iostreams too.
list(APPEND CMAKE_MODULE_PATH /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(ZLIB REQUIRED)
# cpp-httplib (the HTTP port): Debian ships it as a shared library with a pkg-config file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(httplib REQUIRED IMPORTED_TARGET cpp-httplib)

# Debian's OpenImageIO config lists /usr/include/opencv4 among its include directories even when
# OpenCV is not installed, which breaks the generate step; drop include directories that do not exist.
foreach(oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${oiio_target})
    get_target_property(oiio_includes ${oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(oiio_includes)
      set(existing_includes "")
      foreach(dir IN LISTS oiio_includes)
        if(EXISTS "${dir}" OR dir MATCHES "^\\$<")
          list(APPEND existing_includes "${dir}")
        endif()
      endforeach()
      set_target_properties(${oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${existing_includes}")
    endif()
  endif()
endforeach()

if(LIGHTSCOPE_TESTS)
  find_package(GTest REQUIRED)
endif()

# OpenCL (the GPU backend; PoCL in tests). Optional: without it only the Embree backend is built.
find_package(OpenCL 1.2)
