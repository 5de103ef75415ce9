# jamscope-bench: run time against the force balance reached, for the engine's force call, FIRE,
# the Newton polish and the full minimization, in double and long double (docs/benchmarks.md).
add_executable(jamscope-bench bench_engine.cpp)
target_link_libraries(jamscope-bench PRIVATE jamscope_core benchmark::benchmark)

# jamscope-bench-protocols: stepping strategies against the most refined run (docs/benchmarks.md).
add_executable(jamscope-bench-protocols bench_protocols.cpp)
target_link_libraries(jamscope-bench-protocols PRIVATE jamscope_core)

# jamscope-bench-view: frames per second of the packing view (run under xvfb-run).
if(TARGET jamscope_widgets)
  add_executable(jamscope-bench-view bench_view.cpp)
  target_link_libraries(jamscope-bench-view PRIVATE jamscope_widgets Qt6::Test)
endif()

# jamscope-bench-app: engine steps per second under the window, shown and hidden (xvfb-run).
if(TARGET jamscope_window)
  add_executable(jamscope-bench-app bench_app.cpp)
  target_link_libraries(jamscope-bench-app PRIVATE jamscope_window Qt6::Test)
endif()

# jamscope-bench-landscape: the landscape presets on a window, 1 and 2 threads, and the error of
# the located lines against a grid twice as fine (docs/benchmarks.md).
add_executable(jamscope-bench-landscape bench_landscape.cpp)
target_link_libraries(jamscope-bench-landscape PRIVATE jamscope_core)

# jamscope-bench-scaling: time per force call, Newton step, state and located event, and peak
# memory, at one N per process; benchmarks/scaling.py runs it over N and fits the exponents.
add_executable(jamscope-bench-scaling bench_scaling.cpp)
target_link_libraries(jamscope-bench-scaling PRIVATE jamscope_core)

# jamscope-bench-session: CPU time of the app's Step (one Session::advance each) against a Run.
add_executable(jamscope-bench-session bench_session.cpp)
target_link_libraries(jamscope-bench-session PRIVATE jamscope_core)

# jamscope-bench-threads: the force call serial and split over threads (docs/benchmarks.md,
# "Threads").
find_package(Threads REQUIRED)
add_executable(jamscope-bench-threads bench_threads.cpp)
target_link_libraries(jamscope-bench-threads PRIVATE jamscope_core Threads::Threads)
