# nhms_control: see ../CMakeLists.txt
