cmake_minimum_required(VERSION 3.18)
project(lidar_slam VERSION 0.1.0 DESCRIPTION "Reproducible LiDAR SLAM evaluation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LIDAR_SLAM_TESTS "Build the GoogleTest suite" ON)
option(LIDAR_SLAM_BENCHMARKS "Build the Google Benchmark targets" ON)
option(LIDAR_SLAM_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(LIDAR_SLAM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(LIDAR_SLAM_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "The project's shared/ folder")
set(LIDAR_SLAM_DATA_DIR "${CMAKE_BINARY_DIR}/data" CACHE PATH "Where real recordings are unpacked")

set(LIDAR_SLAM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
    -Woverloaded-virtual)
if(LIDAR_SLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LIDAR_SLAM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# oneTBB (libtbb-dev): the task arena compare's methods and each run's frame pipeline share.
find_package(TBB REQUIRED)

# PCL is found by hand: Debian's PCLConfig.cmake drags in VTK's config, which needs MPI's
# CMake targets, and none of that is used here (we need PCD I/O, k-d trees, voxel grids).
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.14 pcl-1.13 pcl-1.12 pcl-1.11 REQUIRED)
set(PCL_LIBS)
foreach(component common io io_ply kdtree search filters octree)
  find_library(PCL_${component}_LIBRARY NAMES pcl_${component} REQUIRED)
  list(APPEND PCL_LIBS ${PCL_${component}_LIBRARY})
endforeach()
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
find_library(LZ4_LIBRARY NAMES lz4 REQUIRED)
find_package(Boost REQUIRED)
# Velodyne captures (libpcap-dev).
find_path(PCAP_INCLUDE_DIR pcap/pcap.h REQUIRED)
find_library(PCAP_LIBRARY NAMES pcap REQUIRED)
# ROS 2 .db3 bags (libsqlite3-dev).
find_package(SQLite3 REQUIRED)
# MCAP bags: zstd- and lz4-compressed chunks (libzstd-dev, liblz4-dev), CRC-32 (zlib1g-dev).
find_path(ZSTD_INCLUDE_DIR zstd.h REQUIRED)
find_library(ZSTD_LIBRARY NAMES zstd REQUIRED)
find_path(LZ4_INCLUDE_DIR lz4frame.h REQUIRED)
find_library(LZ4_LIBRARY NAMES lz4 REQUIRED)
find_package(ZLIB REQUIRED)
# ROS 1 .bag files (librosbag-storage-dev). Its catkin CMake file wants catkin's pluginlib,
# and Debian ships the ROS 2 one, so the library and headers are found directly; bag.h
# includes pluginlib (ROS 2's, under its own include folders) for the encryptor plugins.
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(CLASS_LOADER_INCLUDE_DIR class_loader/multi_library_class_loader.hpp
          PATH_SUFFIXES class_loader REQUIRED)
find_path(RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(RCUTILS_INCLUDE_DIR rcutils/types.h PATH_SUFFIXES rcutils REQUIRED)
find_path(AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_package_prefix.hpp
          PATH_SUFFIXES ament_index_cpp REQUIRED)
set(ROSBAG_LIBS)
foreach(lib rosbag_storage roslz4 bz2 roscpp_serialization rostime cpp_common console_bridge)
  find_library(ROSBAG_${lib}_LIBRARY NAMES ${lib} REQUIRED)
  list(APPEND ROSBAG_LIBS ${ROSBAG_${lib}_LIBRARY})
endforeach()
add_library(lidar_slam_rosbag INTERFACE)
target_include_directories(lidar_slam_rosbag SYSTEM INTERFACE ${ROSBAG_INCLUDE_DIR}
  ${PLUGINLIB_INCLUDE_DIR} ${CLASS_LOADER_INCLUDE_DIR} ${RCPPUTILS_INCLUDE_DIR}
  ${RCUTILS_INCLUDE_DIR} ${AMENT_INDEX_INCLUDE_DIR})
target_link_libraries(lidar_slam_rosbag INTERFACE ${ROSBAG_LIBS})
add_library(lidar_slam_pcl INTERFACE)
target_include_directories(lidar_slam_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIR} ${FLANN_INCLUDE_DIR}
                           ${Boost_INCLUDE_DIRS})
target_link_libraries(lidar_slam_pcl INTERFACE ${PCL_LIBS} ${LZ4_LIBRARY} Eigen3::Eigen)

# One static library per layer (src/<layer>/*.cpp); dependencies point one way:
# common <- config <- io <- frontend <- backend <- eval/sim/report <- app <- cli.
function(lidar_slam_layer layer)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp")
  set(target ls_${layer})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR}/include)
    target_compile_options(${target} PRIVATE ${LIDAR_SLAM_WARNINGS})
    target_link_libraries(${target} PUBLIC ${ARGN})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_SOURCE_DIR}/include)
    target_link_libraries(${target} INTERFACE ${ARGN})
  endif()
endfunction()

lidar_slam_layer(common Eigen3::Eigen)
lidar_slam_layer(config ls_common yaml-cpp)
lidar_slam_layer(io ls_config lidar_slam_pcl ${GeographicLib_LIBRARIES} ${PCAP_LIBRARY}
                  SQLite::SQLite3 ${ZSTD_LIBRARY} ${LZ4_LIBRARY} ZLIB::ZLIB
                  lidar_slam_rosbag)
lidar_slam_layer(frontend ls_io)
lidar_slam_layer(backend ls_frontend Ceres::ceres lidar_slam_pcl)
lidar_slam_layer(eval ls_io nlohmann_json::nlohmann_json)
lidar_slam_layer(report ls_eval ls_frontend nlohmann_json::nlohmann_json)
lidar_slam_layer(sim ls_io)
lidar_slam_layer(app ls_backend ls_eval ls_report ls_sim Threads::Threads TBB::tbb)

file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/src/cli/*.cpp")
add_executable(lidar_slam ${cli_sources})
target_compile_options(lidar_slam PRIVATE ${LIDAR_SLAM_WARNINGS})
target_compile_definitions(lidar_slam PRIVATE LIDAR_SLAM_VERSION="${PROJECT_VERSION}")
target_link_libraries(lidar_slam PRIVATE ls_app CLI11::CLI11)
# The bash completion script is the binary's own account of its options, so it is written by
# the binary after every link and cannot fall behind them.
add_custom_command(TARGET lidar_slam POST_BUILD
                   COMMAND sh -c "\"$1\" completion > \"$2\"" sh $<TARGET_FILE:lidar_slam>
                           ${CMAKE_BINARY_DIR}/lidar_slam.bash
                   VERBATIM)
include(GNUInstallDirs)
install(TARGETS lidar_slam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_BINARY_DIR}/lidar_slam.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME lidar_slam)

if(LIDAR_SLAM_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The real recordings are unpacked into the build tree once, as a CTest fixture.
  add_test(NAME unpack_data
           COMMAND bash ${LIDAR_SLAM_SHARED_DIR}/data/unpack.sh ${LIDAR_SLAM_DATA_DIR})
  set_tests_properties(unpack_data PROPERTIES FIXTURES_SETUP real_data)
  add_custom_target(data COMMAND bash ${LIDAR_SLAM_SHARED_DIR}/data/unpack.sh ${LIDAR_SLAM_DATA_DIR})

  # tests/<layer>/*.cpp -> one executable test_<layer> linked against that layer only, so a
  # half-finished layer never blocks the tests of the layers below it.
  function(lidar_slam_tests layer lib)
    file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/${layer}/*.cpp")
    if(NOT sources)
      return()
    endif()
    add_executable(test_${layer} ${sources})
    target_compile_options(test_${layer} PRIVATE ${LIDAR_SLAM_WARNINGS})
    target_include_directories(test_${layer} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_compile_definitions(test_${layer} PRIVATE
      LIDAR_SLAM_DATA_DIR="${LIDAR_SLAM_DATA_DIR}"
      LIDAR_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      LIDAR_SLAM_BINARY="$<TARGET_FILE:lidar_slam>")
    target_link_libraries(test_${layer} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
    gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60
                         PROPERTIES FIXTURES_REQUIRED real_data LABELS ${layer})
  endfunction()
  lidar_slam_tests(common ls_common)
  lidar_slam_tests(config ls_config)
  lidar_slam_tests(io ls_io)
  lidar_slam_tests(frontend ls_frontend)
  lidar_slam_tests(backend ls_backend)
  lidar_slam_tests(eval ls_eval)
  lidar_slam_tests(report ls_report)
  lidar_slam_tests(sim ls_sim)
  lidar_slam_tests(app ls_app)
  lidar_slam_tests(integration ls_app)
  if(TARGET test_integration)
    add_dependencies(test_integration lidar_slam)
  endif()
  if(TARGET test_app)
    add_dependencies(test_app lidar_slam)
  endif()
endif()

if(LIDAR_SLAM_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/bench/*.cpp")
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${LIDAR_SLAM_WARNINGS})
    target_compile_definitions(${name} PRIVATE LIDAR_SLAM_DATA_DIR="${LIDAR_SLAM_DATA_DIR}"
                                               LIDAR_SLAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE ls_app benchmark::benchmark)
  endforeach()
endif()

if(LIDAR_SLAM_FUZZ)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/tests/fuzz/*.cpp")
  # A target links the layer of its parser only (ls_io for the readers in io/ and config/),
  # so a half-finished back end or app layer never blocks fuzzing the readers.
  set(fuzz_layer_fuzz_baseline ls_eval)
  set(fuzz_layer_fuzz_scenario ls_sim)
  foreach(src ${fuzz_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${LIDAR_SLAM_WARNINGS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    if(DEFINED fuzz_layer_${name})
      target_link_libraries(${name} PRIVATE ${fuzz_layer_${name}})
    else()
      target_link_libraries(${name} PRIVATE ls_io)
    endif()
  endforeach()
endif()
