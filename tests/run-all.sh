#!/usr/bin/env bash
# Every check of Jamscope, as CI runs it (.ci/run runs the README's test command, which ends here):
#   1. the normal build and every test (ctest under xvfb-run);
#   2. an AddressSanitizer + UndefinedBehaviorSanitizer build of the core, the command-line tool,
#      their tests and the fuzz corpus replay (tests/fuzz), at -O1 with assertions on, and those
#      tests run in it: any memory error, leak or undefined behaviour fails them;
#   3. a ThreadSanitizer build of the engine thread and its test (test_worker), run in it.
# The sanitizer trees build only those targets. Run from anywhere; JOBS sets the parallelism
# (default 2). Exits non-zero at the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
jobs=${JOBS:-2}
start=$SECONDS
step() { printf '\n== %s (at %d s)\n' "$*" $((SECONDS - start)); }

# The core and CLI tests of the sanitizer build: all but the VTK reader's (test_vtk links VTK)
# and the long physics checks, which the normal build runs and which exercise no reader or
# other code the listed ones do not.
sanitized_tests=(test_io test_trajectory test_formats test_lammps test_neighbors test_interaction
  test_crystal test_minimizer test_linear_response test_json test_atomic_file test_events
  test_run_limits test_frame_history test_session test_hostile_input test_cli test_strain_cli
  test_hostile_cli)

step "normal build"
cmake -S . -B build
cmake --build build -j"$jobs"
step "all tests"
(cd build && xvfb-run -a ctest -j"$jobs" --output-on-failure)

step "AddressSanitizer + UndefinedBehaviorSanitizer build"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DJAMSCOPE_SANITIZE=address,undefined
cmake --build build-asan -j"$jobs" --target jamscope-cli fuzz_replay "${sanitized_tests[@]}"
step "tests and fuzz corpus under AddressSanitizer + UndefinedBehaviorSanitizer"
# HDF5 asks malloc for absurd sizes on some corrupt files and handles the failure: let malloc
# fail as it would without the sanitizer. tests/asan.supp and tests/lsan.supp name HDF5 1.10's
# own over-read and the memory it keeps for corrupt files, found by the corpus's bit flips.
export ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1:abort_on_error=1:suppressions=$root/tests/asan.supp
export LSAN_OPTIONS=suppressions=$root/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
pattern=$(IFS='|'; echo "${sanitized_tests[*]}")
(cd build-asan && ctest -j"$jobs" --output-on-failure -R "^(${pattern}|fuzz_.*)\$")
unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS

step "ThreadSanitizer build"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -g" -DJAMSCOPE_SANITIZE=thread
cmake --build build-tsan -j"$jobs" --target test_worker
step "test_worker under ThreadSanitizer"
# Qt is not built with ThreadSanitizer: tests/tsan.supp names the races reported inside Qt's own
# code (its atomics and mutexes are invisible to the sanitizer), and only those.
# Under ThreadSanitizer a test function runs 5-15x slower: on a loaded machine the memory-budget
# test took longer than Qt Test's default limit of 300 s per function, so the limit is raised.
TSAN_OPTIONS="suppressions=$root/tests/tsan.supp:halt_on_error=1:second_deadlock_stack=1" \
  QTEST_FUNCTION_TIMEOUT=1200000 build-tsan/bin/test_worker

step "every check passed"
