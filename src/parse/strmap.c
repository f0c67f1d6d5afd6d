/* String -> int hash map (strmap.h). */
#include "parse/strmap.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static char tomb_; /* the address marks a removed slot */
#define TOMB (&tomb_)

/* FNV-1a, 64 bit */
static uint64_t hash(const char* s) {
  uint64_t h = 1469598103934665603ull;
  for (; *s; s++) h = (h ^ (unsigned char)*s) * 1099511628211ull;
  return h;
}

/* slot of key, or (insert) the first free or removed slot on its probe path */
static size_t find(const mgStrMap* m, const char* key, int* found) {
  size_t mask = m->cap - 1, i = (size_t)hash(key) & mask, ins = (size_t)-1;
  *found = 0;
  for (;;) {
    char* k = m->key[i];
    if (!k) return ins != (size_t)-1 ? ins : i;
    if (k == TOMB) {
      if (ins == (size_t)-1) ins = i;
    } else if (strcmp(k, key) == 0) {
      *found = 1;
      return i;
    }
    i = (i + 1) & mask;
  }
}

int mg_strmap_get(const mgStrMap* m, const char* key) {
  if (!m->cap) return -1;
  int found;
  size_t i = find(m, key, &found);
  return found ? m->val[i] : -1;
}

static int grow(mgStrMap* m) {
  size_t cap = m->cap ? 2 * m->cap : 64;
  mgStrMap n = {cap, 0, calloc(cap, sizeof(char*)), malloc(cap * sizeof(int))};
  if (!n.key || !n.val) {
    free(n.key);
    free(n.val);
    return -1;
  }
  for (size_t i = 0; i < m->cap; i++) {
    char* k = m->key[i];
    if (!k || k == TOMB) continue;
    int found;
    size_t j = find(&n, k, &found);
    n.key[j] = k;
    n.val[j] = m->val[i];
    n.used++;
  }
  free(m->key);
  free(m->val);
  *m = n;
  return 0;
}

int mg_strmap_put(mgStrMap* m, const char* key, int val) {
  int found = 0;
  size_t i = m->cap ? find(m, key, &found) : 0;
  if (found) { /* an existing key: no allocation */
    m->val[i] = val;
    return 0;
  }
  if (2 * (m->used + 1) > m->cap) {
    if (grow(m)) return -1;
    i = find(m, key, &found);
  }
  if (!found) {
    size_t len = strlen(key) + 1;
    char* k = malloc(len);
    if (!k) return -1;
    memcpy(k, key, len);
    if (!m->key[i]) m->used++;
    m->key[i] = k;
  }
  m->val[i] = val;
  return 0;
}

void mg_strmap_del(mgStrMap* m, const char* key) {
  if (!m->cap) return;
  int found;
  size_t i = find(m, key, &found);
  if (!found) return;
  free(m->key[i]);
  m->key[i] = TOMB;
}

void mg_strmap_free(mgStrMap* m) {
  for (size_t i = 0; i < m->cap; i++)
    if (m->key[i] != TOMB) free(m->key[i]);
  free(m->key);
  free(m->val);
  memset(m, 0, sizeof(*m));
}
