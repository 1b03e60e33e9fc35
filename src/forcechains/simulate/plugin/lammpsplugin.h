/* The plugin record that LAMMPS' PLUGIN package reads when it runs `plugin load FILE`.

   The pinned LAMMPS wheel ships the headers of its classes (pair.h, neigh_list.h, ...) but
   not this one. It declares only the C interface a plugin needs: the record, the two
   factory signatures and the registration callback, in the layout the PLUGIN package of
   LAMMPS 22 Jul 2025 uses (docs.lammps.org/Developer_plugins.html). */
#ifndef FORCECHAINS_LAMMPSPLUGIN_H
#define FORCECHAINS_LAMMPSPLUGIN_H

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;  // the LAMMPS version the plugin was built for
  const char *style;    // "pair", "fix", ...
  const char *name;     // the style's name in an input
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;  // pair styles: Pair *(LAMMPS *)
    lammpsplugin_factory2 *v2;  // fixes, computes: Fix *(LAMMPS *, int, char **)
  } creator;
  void *handle;  // the dlopen handle LAMMPS passes in
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

#endif
