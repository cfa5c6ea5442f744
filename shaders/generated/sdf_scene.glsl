// The SDF functions of a scene without SDF objects. engine/sdf/codegen.cpp writes the
// real file for a scene that has some, and the path tracer compiles its kernel with it at
// load time (see docs/sdf.md); with none, the traversal's SDF case compiles away.
#define SDF_OBJECT_COUNT 0
