# The engine's data: contact sets, meshes, voxel grids, planar polygons and
# what a contact analysis tells about its contacts.
interlock_module(model SOURCES src/assembly.cpp src/contact_analysis.cpp src/note.cpp src/tolerance_report.cpp PUBLIC interlock::kernel)
