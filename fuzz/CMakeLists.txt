# libFuzzer targets, one per hand-written parser (-DROSE_FUZZ=ON, clang only; scripts/fuzz
# configures build-fuzz/ with the libraries instrumented and runs each against fuzz/corpus/<name>/).
# Target fuzz_<name> belongs to corpus folder <name>; `rose_fuzzers` builds them all.

add_custom_target(rose_fuzzers)

function(rose_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;DEFINITIONS" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_compile_options(fuzz_${name} PRIVATE ${ROSE_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINITIONS})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_DEPS})
  add_dependencies(rose_fuzzers fuzz_${name})
endfunction()

rose_add_fuzzer(image_header SOURCES image_header_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(disparity_png SOURCES disparity_png_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(pfm SOURCES pfm_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(npy SOURCES npy_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(pickle SOURCES pickle_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(tensor_container SOURCES tensor_container_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(yaml_file SOURCES yaml_file_fuzzer.cc DEPS rose::data)
foreach(format kitti2012 kitti2015 drivingstereo middlebury ms2)
  set(file calib.txt)
  if(format STREQUAL "ms2")
    set(file calib.npy)
  endif()
  rose_add_fuzzer(calibration_${format} SOURCES calibration_fuzzer.cc DEPS rose::data
    DEFINITIONS ROSE_CALIBRATION_READER=read_${format}_calibration
                ROSE_CALIBRATION_FILE="${file}")
endforeach()
rose_add_fuzzer(dataset_manifest SOURCES dataset_manifest_fuzzer.cc DEPS rose::data)
rose_add_fuzzer(weather_preset SOURCES weather_preset_fuzzer.cc DEPS rose::translate)
rose_add_fuzzer(depth_cache SOURCES depth_cache_fuzzer.cc DEPS rose::translate)
rose_add_fuzzer(json_text SOURCES json_text_fuzzer.cc DEPS rose::core)
rose_add_fuzzer(shard_merge SOURCES shard_merge_fuzzer.cc DEPS rose::eval)
