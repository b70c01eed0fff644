# proassist-planner: the native conformant planner (one binary, no dependencies).
add_executable(proassist-planner
    src/main.cpp src/task.cpp src/states.cpp src/gates.cpp src/hmax.cpp src/evaluator.cpp src/joint_relaxed.cpp
    src/belief_search.cpp src/plan_check.cpp src/cegar.cpp src/plan_shorten.cpp)
target_compile_features(proassist-planner PRIVATE cxx_std_17)
set_target_properties(proassist-planner PROPERTIES CXX_EXTENSIONS OFF)
target_compile_options(proassist-planner PRIVATE -Wall -Wextra)
find_package(Threads REQUIRED)
target_link_libraries(proassist-planner PRIVATE Threads::Threads)
