# The benchmark program of `./run bench` (bench/run_bench.py runs it with the Python peers).
add_executable(fetrans_bench fetrans_bench.cpp)
target_link_libraries(fetrans_bench PRIVATE fetrans_io fetrans_compile_options)
