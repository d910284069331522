# The data model and the file formats, in parts that each tool links as it needs
# (docs/design.md, "Layout and data flow"). Third-party libraries are linked PRIVATE
# and only by the part that uses them.
add_subdirectory(model)        # shardkit_model: the plain data-model headers
add_subdirectory(parallel)     # shardkit_parallel: the one parallel layer (oneTBB)
add_subdirectory(files)        # shardkit_files: reading inputs whole, atomic outputs
add_subdirectory(gltf_common)  # shardkit_gltf_io: glTF parsing shared by import and interchange
add_subdirectory(import)       # shardkit_import: mesh readers (fracture)
add_subdirectory(interchange)  # shardkit_interchange: parts, animation, tracks (all three tools)
add_subdirectory(frames)       # shardkit_frames: EXR frames, PNG previews, textures (render)
