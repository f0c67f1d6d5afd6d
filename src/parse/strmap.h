/* A string -> int hash map (open addressing, linear probing, FNV-1a) for the
 * loaders' name lookups: parameters, duplicate keys and element names, so
 * that a model of n names loads in O(n), not O(n^2). Keys are copied. */
#ifndef MAGLEV_PARSE_STRMAP_H
#define MAGLEV_PARSE_STRMAP_H

#include <stddef.h>

typedef struct mgStrMap {
  size_t cap;   /* slots (a power of two, 0: empty map) */
  size_t used;  /* slots holding a key or a tombstone */
  char** key;   /* (cap) owned copies, NULL: free, MG_STRMAP_TOMB: removed */
  int* val;     /* (cap) values */
} mgStrMap;

/* Value of key, or -1 when absent. */
int mg_strmap_get(const mgStrMap* m, const char* key);

/* Set the value of key (inserting it). Returns 0, or -1 when out of memory. */
int mg_strmap_put(mgStrMap* m, const char* key, int val);

/* Remove key (nothing if absent). */
void mg_strmap_del(mgStrMap* m, const char* key);

/* Free the map's storage (the map is left empty). */
void mg_strmap_free(mgStrMap* m);

#endif
