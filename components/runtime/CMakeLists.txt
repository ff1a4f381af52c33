# Component base, registry and the process host (composition).
add_library(mavstack_runtime src/registry.cpp src/process.cpp src/deployment.cpp)
add_library(mavstack::runtime ALIAS mavstack_runtime)
target_include_directories(mavstack_runtime PUBLIC include)
target_link_libraries(mavstack_runtime PUBLIC mavstack::dds mavstack::config PRIVATE mavstack::common)
