# The app's engine side (worker thread, session frames): a library so tests can drive it.
add_library(jamscope_engine_thread STATIC Engine.cpp EngineWorker.cpp)
target_include_directories(jamscope_engine_thread PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(jamscope_engine_thread PUBLIC jamscope_core Qt6::Core)
