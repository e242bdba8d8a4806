# saltbed's outputs (saltbed::io): the rows of hops.csv, collisions.csv and
# beds.csv, the summaries computed from them, and files that appear whole or
# not at all. Below the command line and the explorer, which both write
# runs; above the engine, which knows nothing of files.

find_package(nlohmann_json 3.10 REQUIRED)

add_library(saltbed_io STATIC src/output_file.cpp src/run_rows.cpp)
add_library(saltbed::io ALIAS saltbed_io)
target_include_directories(saltbed_io PUBLIC include)
target_link_libraries(saltbed_io PUBLIC saltbed::core nlohmann_json::nlohmann_json
                      PRIVATE saltbed::support
                      PRIVATE saltbed::compile_options)
