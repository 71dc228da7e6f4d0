# nhms_experiment: see ../CMakeLists.txt
