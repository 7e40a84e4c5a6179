# Project-wide warning flags, applied per target through hrlnav_warnings().
function(hrlnav_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wconversion -Wno-sign-conversion -Wnull-dereference -Wimplicit-fallthrough)
endfunction()
