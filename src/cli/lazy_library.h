// tvplan cli — a shared library opened on its first use, and forwarders to its functions.
//
// The tvplan executable defines the entry points of libOSMesa, libcairo and libassimp itself
// (osmesa_loader.cpp, cairo_loader.cpp, assimp_loader.cpp) and links none of them (issue 21
// item 2: mapping and relocating them cost most of an easy run's start-up). Each forwarder looks
// its function up in the library the first time it is called; the library is opened then.
#pragma once

#include <dlfcn.h>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace tvplan::cli {

/// The first of `names` that dlopen finds (RTLD_NOW | RTLD_LOCAL); if none is found, throws
/// "cannot load LIBRARY for PURPOSE: why" (library_name e.g. "libOSMesa", purpose e.g. "the
/// pictures"). Call it once per library (a function-local static).
inline void* open_library(std::initializer_list<const char*> names, const char* library_name, const char* purpose) {
  std::string why = "no file name given";
  for (const char* name : names) {
    if (void* l = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return l;
    why = dlerror();
  }
  throw std::runtime_error(std::string("cannot load ") + library_name + " for " + purpose + ": " + why);
}

/// The library's own definition of `name` (dlsym on its handle, never the executable's
/// forwarder); throws if it has none.
inline void* library_symbol(void* library, const char* library_name, const char* name) {
  void* f = dlsym(library, name);
  if (!f) throw std::runtime_error(std::string(library_name) + " has no " + name);
  return f;
}

}  // namespace tvplan::cli

/// Defines `void* symbol_of(const char* name)` (internal linkage): the library's own definition
/// of `name`, the library — the first of the file names `...` that dlopen finds — opened on the
/// first call and kept (a function-local static). `library_name` and `purpose` word the error.
#define TVPLAN_LAZY_LIBRARY(symbol_of, library_name, purpose, ...)                               \
  namespace {                                                                                   \
  void* symbol_of(const char* name) {                                                           \
    static void* const library = ::tvplan::cli::open_library({__VA_ARGS__}, library_name, purpose); \
    return ::tvplan::cli::library_symbol(library, library_name, name);                          \
  }                                                                                             \
  }

/// One forwarder: `ret call name params` looks the real `name` up once through `symbol_of`
/// (a function const char* → void*), then calls it with `args`. `call` is the calling
/// convention macro of the library's header (GLAPIENTRY), or empty.
#define TVPLAN_LAZY_FORWARD(symbol_of, ret, call, name, params, args)                    \
  ret call name params {                                                                 \
    static const auto real = reinterpret_cast<ret(call*) params>(symbol_of(#name));      \
    return real args;                                                                    \
  }
