# The saltbed engine. It links Eigen (and header-only Random123 and
# Boost.Math) and nothing graphical: it must configure and build with Cairo, GL and ImGui absent.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# Header-only Boost.Math: TOMS 748 bracketing root finder for contact times.
find_package(Boost 1.74 REQUIRED)
# toml++ for scene files (src/scene_file.cpp); Debian ships it compiled
# (libtomlplusplus.so), its target adds TOML_HEADER_ONLY=0.
find_package(tomlplusplus REQUIRED)
find_path(SALTBED_RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED
          DOC "Random123 counter-based generators (Debian: librandom123-dev)")

add_library(saltbed_core
  src/bed/lattice_row.cpp
  src/bed/lee_hsu.cpp
  src/bed/level_bed.cpp
  src/bed/level_contact.cpp
  src/bed/loukertchenko.cpp
  src/bed/nino_garcia.cpp
  src/bed/sphere_bed.cpp
  src/bed_generator.cpp
  src/bed_model.cpp
  src/clustered_mean.cpp
  src/basset.cpp
  src/bed_statistics.cpp
  src/collision.cpp
  src/contact.cpp
  src/descriptors.cpp
  src/drag_law.cpp
  src/edit_distance.cpp
  src/ensemble.cpp
  src/flight_integrator.cpp
  src/flight_model.cpp
  src/flight_step.cpp
  src/flow_profile.cpp
  src/impact_description.cpp
  src/impulse_law.cpp
  src/number_text.cpp
  src/outline.cpp
  src/require.cpp
  src/random_stream.cpp
  src/saltation.cpp
  src/scene_flight.cpp
  src/scene_docs.cpp
  src/scene_errors.cpp
  src/scene_file.cpp
  src/scene_rules.cpp
  src/scene_schema.cpp
  src/section.cpp
  src/section_study.cpp
  src/shields.cpp
  src/table1.cpp
  src/toml_text.cpp
  src/trajectory_stepper.cpp
  src/accuracy_study.cpp)
add_library(saltbed::core ALIAS saltbed_core)

target_include_directories(saltbed_core
  PUBLIC include
  PRIVATE ${SALTBED_RANDOM123_INCLUDE_DIR})
target_link_libraries(saltbed_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE Boost::headers
  PRIVATE tomlplusplus::tomlplusplus
  PRIVATE saltbed::compile_options)
target_compile_features(saltbed_core PUBLIC cxx_std_20)
