/* Preloaded (LD_PRELOAD) by tools/run-sanitized-tests.sh into every test
 * process: Mesa's driver libraries are never unloaded.
 *
 * Why: eglTerminate and GLX teardown dlclose swrast_dri.so (and glvnd its
 * vendor library). Driver state that lives until exit, referenced from the
 * driver's own globals, then loses those roots; LeakSanitizer, which runs
 * after, reports it as leaked from "<unknown module>" (the unmapped driver),
 * so no suppression by library name can match. Kept loaded, the memory stays
 * reachable from the driver's globals, exactly as in a process that never
 * unloads it, and no report is needed or suppressed. Every other library
 * (Adit's plugins among them) is closed as usual.
 *
 * Only dlclose is replaced: dlopen keeps its caller (for $ORIGIN and
 * RUNPATH lookup). The library defines no allocation function, so the
 * sanitizer runtime still intercepts malloc first (hence
 * verify_asan_link_order=0 in the script is safe). */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <string.h>

static int ends_with(const char *text, const char *suffix) {
  size_t n = strlen(text), m = strlen(suffix);
  return n >= m && strcmp(text + n - m, suffix) == 0;
}

static int is_mesa_driver(const char *path) {
  const char *slash = strrchr(path, '/');
  const char *name = slash ? slash + 1 : path;
  /* swrast_dri.so and the other DRI drivers; glvnd's Mesa vendor libraries. */
  return ends_with(name, "_dri.so") || strncmp(name, "libEGL_mesa.so", 14) == 0 ||
         strncmp(name, "libGLX_mesa.so", 14) == 0;
}

int dlclose(void *handle) {
  static int (*next_dlclose)(void *);
  if (!next_dlclose) next_dlclose = (int (*)(void *))dlsym(RTLD_NEXT, "dlclose");
  void *const library = handle; /* may be null: the real dlclose reports that */
  struct link_map *map = NULL;
  if (library != NULL && dlinfo(library, RTLD_DI_LINKMAP, &map) == 0 && map && map->l_name &&
      is_mesa_driver(map->l_name))
    return 0;
  return next_dlclose(handle);
}
