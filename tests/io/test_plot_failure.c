/* The library never exits, PLplot does (plexit calls exit() on a missing
 * driver or font file): a plot whose driver cannot be found (PLPLOT_DRV_DIR
 * pointing at an empty directory) returns -1 with PLplot's reason, leaves
 * neither the plot nor a temporary, and this process goes on; the same plot
 * with the drivers found is written. (plot.c draws in a child process.) */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "check.h"
#include "maglev/plot.h"

static int debris(const char* dir) {
  DIR* d = opendir(dir);
  int n = 0;
  struct dirent* e;
  while (d && (e = readdir(d)) != NULL) n += strncmp(e->d_name, ".maglev-", 8) == 0;
  if (d) closedir(d);
  return n;
}

int main(void) {
  const char* dir = MG_BINARY_DIR "/plot_failure";
  char empty[1024], path[1024], err[512];
  mkdir(dir, 0777);
  snprintf(empty, sizeof(empty), "%s/no_drivers", dir);
  mkdir(empty, 0777);
  snprintf(path, sizeof(path), "%s/p.png", dir);
  remove(path);
  double x[5] = {0, 1.25, 2.385, 3.5, 4.75}, y[5] = {0.5, -1.5, 2.25, 0.125, 1.0};
  mgPlotSeries s = {"y", 5, x, y, 0};
  mgPlotSpec spec = {"failing driver", "x", "y", 0, 0};
  const char* old = getenv("PLPLOT_DRV_DIR");
  setenv("PLPLOT_DRV_DIR", empty, 1);
  int rc = mg_plot_write(path, &spec, 1, &s, err, sizeof(err));
  printf("message: %s\n", err);
  check_int("no drivers: mg_plot_write returns -1 (and the process goes on)", rc, -1);
  check_true("the message is PLplot's reason", strstr(err, "PLplot") && strstr(err, "driver"));
  struct stat st;
  check_true("no plot file", stat(path, &st) != 0);
  check_int("no temporary left", debris(dir), 0);
  if (old)
    setenv("PLPLOT_DRV_DIR", old, 1);
  else
    unsetenv("PLPLOT_DRV_DIR");
  rc = mg_plot_write(path, &spec, 1, &s, err, sizeof(err));
  check_int("drivers found: the plot is written", rc, 0);
  check_true("a non-empty PNG", stat(path, &st) == 0 && st.st_size > 1000);
  check_int("no temporary left", debris(dir), 0);
  return mg_check_done();
}
