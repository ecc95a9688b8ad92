add_executable(farlab-headless main.cpp)
