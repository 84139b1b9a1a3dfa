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
#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace {

/// libassimp, opened on the first call (thread-safe: a function-local static).
void* assimp_library() {
  static void* const library = [] {
    void* l = dlopen("libassimp.so.5", RTLD_NOW | RTLD_LOCAL);
    if (!l) l = dlopen("libassimp.so", RTLD_NOW | RTLD_LOCAL);
    if (!l) throw std::runtime_error(std::string("cannot load libassimp for the mesh files: ") + dlerror());
    return l;
  }();
  return library;
}

/// The library's own definition of `name` (dlsym on its handle, never this file's forwarder).
void* assimp_symbol(const char* name) {
  void* f = dlsym(assimp_library(), name);
  if (!f) throw std::runtime_error(std::string("libassimp has no ") + name);
  return f;
}

}  // namespace

// One forwarder per entry point: look the real one up once, then call it.
#define TVPLAN_ASSIMP_FORWARD(ret, name, params, args)                                        \
  ret name params {                                                                           \
    static const auto real = reinterpret_cast<ret(*) params>(assimp_symbol(#name));           \
    return real args;                                                                         \
  }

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
