# pa_core: what the native planner and the Python extensions share, compiled once: the
# task file's reader, the state table, R's compiled utility tree.
add_library(pa_core STATIC src/task.cpp src/fields.cpp src/states.cpp src/search/utility_tree.cpp)
target_compile_features(pa_core PUBLIC cxx_std_17)
set_target_properties(pa_core PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
target_compile_options(pa_core PRIVATE -Wall -Wextra)

# proassist-planner: the native conformant planner (one binary, no dependencies).
add_executable(proassist-planner
    src/main.cpp src/query.cpp src/gates.cpp src/hmax.cpp src/evaluator.cpp src/joint_relaxed.cpp
    src/belief_search.cpp src/plan_check.cpp src/case_split.cpp src/cegar.cpp src/plan_shorten.cpp)
target_compile_features(proassist-planner PRIVATE cxx_std_17)
set_target_properties(proassist-planner PROPERTIES CXX_EXTENSIONS OFF)
target_compile_options(proassist-planner PRIVATE -Wall -Wextra)
find_package(Threads REQUIRED)
target_link_libraries(proassist-planner PRIVATE pa_core Threads::Threads)
