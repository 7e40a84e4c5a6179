# ASan + UBSan for the whole build (CI runs the test suite under them). Such builds
# also check the code's own invariants loudly, as a debug build does, even where
# the build type defines NDEBUG.
if(HRLNAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(HRLNAV_CHECK_INVARIANTS)
endif()
