# Programs that make the repository's own files (not installed).
add_executable(make_bundled_fields make_bundled_fields.cpp)
target_link_libraries(make_bundled_fields PRIVATE rumex::dtsp rumex::freespace rumex::geo rumex::io nlohmann_json::nlohmann_json fmt::fmt)
