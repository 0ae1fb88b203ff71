foreach(subject
    atomic_file calibration_io catalog dataset_indexer dataset_manifest disparity_interpolation
    disparity_io drivingstereo_adapter freed_memory
    image_io kitti2012_adapter kitti2015_adapter median middlebury2014_adapter ms2_adapter
    pickled_arrays procedural_noise recording_pipeline rendition_name rendition_store setting_text
    settings_reader
    sceneflow_adapter street_scene tensor_container training_exposure yaml_file)
  rose_add_test(data_${subject} SOURCES ${subject}_test.cc DEPS rose::data SQLiteCpp)
endforeach()
