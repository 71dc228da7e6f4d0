# nhms_transport: see ../CMakeLists.txt
