# An outside project that uses an installed Sinew: the kernels of my_leg.yaml, generated at
# build time by sinew_add_model, and the runtime's solvers. Configure it with the prefix Sinew
# was installed to:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build-consumer && build-consumer/my_leg_demo
cmake_minimum_required(VERSION 3.20)
project(sinew_consumer LANGUAGES CXX)

find_package(Sinew REQUIRED)

sinew_add_model(my_leg SPEC my_leg.yaml
                KERNELS potential potential_gradient potential_hessian mass_matrix gravity
                DYNAMICS on)

add_executable(my_leg_demo main.cpp)
target_link_libraries(my_leg_demo PRIVATE my_leg)
