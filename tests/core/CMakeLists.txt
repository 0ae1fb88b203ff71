foreach(subject
    atomic_file freed_memory json_text median output_file procedural_noise setting_text
    settings_reader option_table)
  rose_add_test(core_${subject} SOURCES ${subject}_test.cc DEPS rose::core)
endforeach()
