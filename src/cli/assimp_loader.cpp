// The entry points of assimp's C interface that src/io/mesh_file.cpp calls, resolved from
// libassimp when a mesh file is first read instead of when the program starts.
//
// Why: mapping and relocating libassimp and the libraries it brings (draco, minizip) cost the
// tvplan executable about 7 ms of processor time at every start (a program linked with
// -lassimp alone: 7.4–9.1 ms task-clock, without it 1.4 ms), and most scenes have no mesh file
// (issue 21 item 2). The tvplan executable links this file and drops libassimp from its needed
// libraries (--as-needed, CMakeLists.txt); the tests and tools link libassimp itself. As in
// osmesa_loader.cpp, the prototypes come from <assimp/cimport.h>, so a forwarder whose
// signature disagrees with the header does not compile.
#include <assimp/cimport.h>

#include "cli/lazy_library.h"

TVPLAN_LAZY_LIBRARY(assimp_symbol, "libassimp", "the mesh files", "libassimp.so.5", "libassimp.so")

#define TVPLAN_ASSIMP_FORWARD(ret, name, params, args) TVPLAN_LAZY_FORWARD(assimp_symbol, ret, , name, params, args)

extern "C" {
TVPLAN_ASSIMP_FORWARD(aiPropertyStore*, aiCreatePropertyStore, (void), ())
TVPLAN_ASSIMP_FORWARD(void, aiReleasePropertyStore, (aiPropertyStore* p), (p))
TVPLAN_ASSIMP_FORWARD(void, aiSetImportPropertyInteger, (aiPropertyStore* store, const char* szName, int value),
                      (store, szName, value))
TVPLAN_ASSIMP_FORWARD(const aiScene*, aiImportFileExWithProperties,
                      (const char* pFile, unsigned int pFlags, aiFileIO* pFS, const aiPropertyStore* pProps),
                      (pFile, pFlags, pFS, pProps))
TVPLAN_ASSIMP_FORWARD(void, aiReleaseImport, (const aiScene* pScene), (pScene))
TVPLAN_ASSIMP_FORWARD(const char*, aiGetErrorString, (void), ())
}
