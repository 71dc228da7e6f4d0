# nhms_plant: see ../CMakeLists.txt
