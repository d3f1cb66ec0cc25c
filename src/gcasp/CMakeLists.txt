# Modules, lowest first. A module may only depend on modules listed above it.
add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(eval)
add_subdirectory(qa)
