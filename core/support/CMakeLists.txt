# saltbed's internal utilities (saltbed::support): the shortest-double
# printer, the thread pool's parallel_for and the angle histogram. They are
# not part of the engine's interface: no public header of saltbed::core
# includes them, core links them privately, and each module above that uses
# one links this library by name.

add_library(saltbed_support STATIC src/number_text.cpp)
add_library(saltbed::support ALIAS saltbed_support)
target_include_directories(saltbed_support PUBLIC include)
target_link_libraries(saltbed_support PUBLIC Threads::Threads PRIVATE saltbed::compile_options)
target_compile_features(saltbed_support PUBLIC cxx_std_20)
