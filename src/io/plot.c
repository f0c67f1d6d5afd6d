/* Line and scatter plots, one or several stacked panels, to PNG (pngcairo),
 * SVG (built-in svg driver) or PDF (pdfcairo) through PLplot.
 *
 * The library never prints and never exits, and PLplot calls exit() on its
 * fatal errors (a missing driver or font file, a driver that cannot open its
 * output), which no check of the inputs can rule out. So the inputs are
 * checked first (format, file, panels, finite ranges), and then the drawing
 * runs in a child process (fork): PLplot's exit handler and its messages
 * (stderr, the abort handler) go to a pipe, the child writes a temporary
 * file next to the plot and ends with _exit; the parent renames the file
 * into place when the child succeeded, and otherwise removes it and returns
 * the child's message. A crash of a driver cannot take the caller down
 * either. */
#include "maglev/plot.h"

#include <errno.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* page layout in pixels (points for PDF) */
#define PAGE_W 960
#define PAGE_H1 640      /* one panel */
#define PANEL_H 210      /* each of several panels */
#define PAGE_TOP 50      /* room for the page title */
#define PAGE_BOTTOM 20
#define LEGEND_MAX 16    /* legend entries per panel */
#define NCOLORS 8
#define PAGE_DPI 90.0    /* pixels per inch of the page */
#define CHAR_MM 3.2      /* character height, mm */

/* ---- the drawing child: its messages go to fd 2, which is the pipe */

/* the child's end: _exit (no atexit handler of the parent runs twice); a
 * coverage build first writes the child's counters (gcov writes them at
 * exit, which _exit skips) */
#ifdef MAGLEV_GCOV
void __gcov_dump(void);
#define CHILD_END(code) (__gcov_dump(), _exit(code))
#else
#define CHILD_END(code) _exit(code)
#endif
static void child_abort(PLCHAR_VECTOR msg) {
  if (msg) {
    ssize_t r = write(2, msg, strlen(msg));
    r = write(2, "\n", 1);
    (void)r;
  }
}

/* PLplot's exit handler: the message, then the child ends here (plexit
 * would call exit() and run the parent's atexit handlers) */
static int child_exit(PLCHAR_VECTOR msg) {
  child_abort(msg);
  CHILD_END(3);
  return 1;
}

static int ends_with(const char* s, const char* suf) {
  size_t n = strlen(s), m = strlen(suf);
  if (n < m) return 0;
  for (size_t i = 0; i < m; i++) {
    char a = s[n - m + i], b = suf[i];
    if (a >= 'A' && a <= 'Z') a = (char)(a - 'A' + 'a');
    if (a != b) return 0;
  }
  return 1;
}

/* the axis value as plotted (log10 on log axes); 0 if unusable */
static int axis_val(double v, int logax, double* out) {
  if (!isfinite(v)) return 0;
  if (logax) {
    if (!(v > 0)) return 0;
    *out = log10(v);
  } else {
    *out = v;
  }
  return 1;
}

typedef struct {
  double xmin, xmax, ymin, ymax;
  int npts, nmax;
} Range;

/* data range of a panel on its plotted axes; npts = 0 if nothing finite */
static Range panel_range(const mgPlotPanel* p) {
  Range r = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, 0, 0};
  for (int s = 0; s < p->nseries; s++) {
    const mgPlotSeries* se = &p->series[s];
    if (se->n > r.nmax) r.nmax = se->n;
    for (int i = 0; i < se->n; i++) {
      double x, y;
      if (!axis_val(se->x[i], p->spec.logx, &x) || !axis_val(se->y[i], p->spec.logy, &y)) continue;
      r.xmin = fmin(r.xmin, x);
      r.xmax = fmax(r.xmax, x);
      r.ymin = fmin(r.ymin, y);
      r.ymax = fmax(r.ymax, y);
      r.npts++;
    }
  }
  if (r.npts == 0) return r;
  double sx = fmax(fabs(r.xmin), fabs(r.xmax)), sy = fmax(fabs(r.ymin), fabs(r.ymax));
  /* a flat range (or one below rounding) gets a width */
  if (!(r.xmax - r.xmin > 1e-12 * sx)) {
    double h = sx > 0 ? 1e-3 * sx : 1;
    r.xmin -= h, r.xmax += h;
  }
  if (!(r.ymax - r.ymin > 1e-12 * sy)) {
    double h = sy > 0 ? 1e-3 * sy : 1;
    r.ymin -= h, r.ymax += h;
  }
  /* log axes show the top 8 decades (PLplot labels every decade) */
  if (p->spec.logy && r.ymax - r.ymin > 8) r.ymin = r.ymax - 8;
  if (p->spec.logx && r.xmax - r.xmin > 8) r.xmin = r.xmax - 8;
  double py = 0.05 * (r.ymax - r.ymin);
  r.ymin -= py;
  r.ymax += py;
  return r;
}

static void colors(void) {
  plscolbg(255, 255, 255);
  plscol0(1, 0, 0, 0); /* axes and text: black */
  static const int rgb[NCOLORS][3] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},
                                      {148, 103, 189}, {255, 127, 14}, {140, 86, 75},
                                      {227, 119, 194}, {127, 127, 127}};
  for (int i = 0; i < NCOLORS; i++) plscol0(2 + i, rgb[i][0], rgb[i][1], rgb[i][2]);
}

/* draw one panel in viewport (x0, x1, y0, y1) of the page */
static void draw_panel(const mgPlotPanel* p, Range r, double vy0, double vy1, int xlabel, PLFLT* bx,
                       PLFLT* by) {
  plvpor(0.12, 0.95, vy0, vy1);
  plwind(r.xmin, r.xmax, r.ymin, r.ymax);
  plcol0(1);
  plbox(p->spec.logx ? "bcnstl" : "bcnst", 0, 0, p->spec.logy ? "bcnstvl" : "bcnstv", 0, 0);
  pllab(xlabel && p->spec.xlabel ? p->spec.xlabel : "", p->spec.ylabel ? p->spec.ylabel : "",
        p->spec.title ? p->spec.title : "");
  PLINT opt[LEGEND_MAX], tcol[LEGEND_MAX], lcol[LEGEND_MAX], lsty[LEGEND_MAX], mcol[LEGEND_MAX];
  PLFLT lwid[LEGEND_MAX], msc[LEGEND_MAX];
  PLCHAR_VECTOR text[LEGEND_MAX], sym[LEGEND_MAX];
  int nleg = 0;
  for (int s = 0; s < p->nseries; s++) {
    const mgPlotSeries* se = &p->series[s];
    int m = 0;
    for (int i = 0; i < se->n; i++) {
      double x, y;
      if (axis_val(se->x[i], p->spec.logx, &x) && axis_val(se->y[i], p->spec.logy, &y)) {
        bx[m] = x;
        by[m] = y;
        m++;
      }
    }
    int ci = p->color ? p->color[s] : s;
    PLINT col = 2 + (ci >= 0 ? ci : 0) % NCOLORS;
    plcol0(col);
    plwidth(1.5);
    const char* mk = se->points == 2 ? "x" : "#(728)";
    if (se->points && m > 0)
      plstring(m, bx, by, mk);
    else if (m > 1)
      plline(m, bx, by);
    if (p->legend && se->label && nleg < LEGEND_MAX) {
      opt[nleg] = se->points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
      tcol[nleg] = 1;
      lcol[nleg] = col;
      mcol[nleg] = col;
      lsty[nleg] = 1;
      lwid[nleg] = 1.5;
      msc[nleg] = 1.0;
      sym[nleg] = mk;
      text[nleg] = se->label;
      nleg++;
    }
  }
  plwidth(1.0);
  if (nleg > 0) {
    PLFLT lw, lh;
    PLINT nsym[LEGEND_MAX];
    for (int i = 0; i < nleg; i++) nsym[i] = 1;
    plcol0(1);
    pllegend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
             PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE, 0.02, 0.02, 0.1, 0, 1, 1, 0,
             0, nleg, opt, 1.0, 0.9, 2.0, 0.0, tcol, text, NULL, NULL, NULL, NULL, lcol, lsty, lwid,
             mcol, msc, nsym, sym);
  }
}

/* the drawing, in the plotting child (PLplot may exit() here) */
static void draw_page(const char* path, const char* dev, const char* title, int npanel,
                      const mgPlotPanel* panel, const Range* rg, PLFLT* bx, PLFLT* by) {
  int H = npanel == 1 ? PAGE_H1 : PAGE_TOP + PAGE_BOTTOM + PANEL_H * npanel;
  PLINT strm;
  plsexit(child_exit);
  plsabort(child_abort);
  plmkstrm(&strm);
  plsdev(dev);
  plsfnam(path);
  /* the page in pixels at a fixed resolution, so that text keeps its size on tall pages */
  plspage(PAGE_DPI, PAGE_DPI, PAGE_W, H, 0, 0);
  colors();
  plinit();
  pladv(0);
  plschr(CHAR_MM, 1.0);
  if (npanel == 1) {
    mgPlotPanel one = panel[0];
    if (!one.spec.title) one.spec.title = title;
    draw_panel(&one, rg[0], 0.12, 0.90, 1, bx, by);
  } else {
    if (title) {
      plvpor(0.12, 0.95, 0.0, 1.0 - 10.0 / H);
      plcol0(1);
      plmtex("t", 0.0, 0.5, 0.5, title);
    }
    for (int k = 0; k < npanel; k++) {
      double top = PAGE_TOP + (double)PANEL_H * k, bot = top + PANEL_H;
      /* inside the panel: 12 px above the box, 48 px below it for the numbers */
      double vy1 = 1.0 - (top + 12.0) / H, vy0 = 1.0 - (bot - 48.0 + (k == npanel - 1 ? 14 : 0)) / H;
      draw_panel(&panel[k], rg[k], vy0, vy1, k == npanel - 1, bx, by);
    }
  }
  plend1();
}

int mg_plot_write_panels(const char* path, const char* title, int npanel, const mgPlotPanel* panel,
                         char* err, size_t errsz) {
  const char* dev;
  if (!path) {
    snprintf(err, errsz, "no plot file name");
    return -1;
  }
  if (ends_with(path, ".png"))
    dev = "pngcairo";
  else if (ends_with(path, ".svg"))
    dev = "svg";
  else if (ends_with(path, ".pdf"))
    dev = "pdfcairo";
  else {
    snprintf(err, errsz, "%s: unknown plot format (use .png, .svg or .pdf)", path);
    return -1;
  }
  if (npanel < 1 || npanel > MG_PLOT_MAX_PANELS || !panel) {
    snprintf(err, errsz, "%s: %d panels (1 to %d on a page)", path, npanel, MG_PLOT_MAX_PANELS);
    return -1;
  }
  Range rg[MG_PLOT_MAX_PANELS];
  int nmax = 1;
  for (int k = 0; k < npanel; k++) {
    rg[k] = panel_range(&panel[k]);
    if (rg[k].npts == 0 || !isfinite(rg[k].xmax - rg[k].xmin) || !isfinite(rg[k].ymax - rg[k].ymin)) {
      snprintf(err, errsz, "%s: nothing to plot%s%s%s (no finite%s points)", path,
               npanel > 1 ? " in panel '" : "", npanel > 1 && panel[k].spec.ylabel ? panel[k].spec.ylabel : "",
               npanel > 1 ? "'" : "", panel[k].spec.logx || panel[k].spec.logy ? " positive" : "");
      return -1;
    }
    if (rg[k].nmax > nmax) nmax = rg[k].nmax;
  }
  /* the temporary next to the plot (the check that the place is writable) */
  char tmp[4200];
  const char* slash = strrchr(path, '/');
  if (slash)
    snprintf(tmp, sizeof(tmp), "%.*s/.maglev-plot.XXXXXX", (int)(slash - path), path);
  else
    snprintf(tmp, sizeof(tmp), ".maglev-plot.XXXXXX");
  int tfd = mkstemp(tmp);
  if (tfd < 0) {
    snprintf(err, errsz, "%s: cannot write: %s", path, strerror(errno));
    return -1;
  }
  close(tfd);
  PLFLT* bx = malloc((size_t)nmax * sizeof(PLFLT));
  PLFLT* by = malloc((size_t)nmax * sizeof(PLFLT));
  int pfd[2] = {-1, -1};
  if (!bx || !by || pipe(pfd)) {
    free(bx);
    free(by);
    unlink(tmp);
    snprintf(err, errsz, "%s: %s", path, !bx || !by ? "out of memory" : strerror(errno));
    return -1;
  }
  fflush(NULL); /* nothing buffered is written twice by the child */
  pid_t pid = fork();
  if (pid < 0) {
    snprintf(err, errsz, "%s: cannot start the plotting process: %s", path, strerror(errno));
    close(pfd[0]), close(pfd[1]);
    free(bx), free(by);
    unlink(tmp);
    return -1;
  }
  if (pid == 0) { /* the child: draw, _exit */
    close(pfd[0]);
    dup2(pfd[1], 2);
    draw_page(tmp, dev, title, npanel, panel, rg, bx, by);
    CHILD_END(0);
  }
  close(pfd[1]);
  char msg[1024];
  size_t nm = 0;
  for (;;) { /* the child's messages (bounded), until it closes the pipe */
    char buf[512];
    ssize_t r = read(pfd[0], buf, sizeof(buf));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    for (ssize_t i = 0; i < r && nm + 1 < sizeof(msg); i++) msg[nm++] = buf[i];
  }
  msg[nm] = 0;
  close(pfd[0]);
  int wst = 0;
  while (waitpid(pid, &wst, 0) < 0 && errno == EINTR) {
  }
  free(bx);
  free(by);
  struct stat st;
  int ok = WIFEXITED(wst) && WEXITSTATUS(wst) == 0 && stat(tmp, &st) == 0 && st.st_size > 0;
  if (ok && rename(tmp, path) == 0) return 0;
  unlink(tmp);
  /* the message in one line: the first line PLplot gave */
  char* line = msg;
  while (*line == '\n' || *line == ' ' || *line == '*') line++;
  line[strcspn(line, "\n")] = 0;
  if (ok)
    snprintf(err, errsz, "%s: cannot rename the plot into place: %s", path, strerror(errno));
  else if (WIFSIGNALED(wst))
    snprintf(err, errsz, "%s: the plotting process (PLplot %s) ended by signal %d%s%s", path, dev,
             WTERMSIG(wst), line[0] ? ": " : "", line);
  else
    snprintf(err, errsz, "%s: PLplot (%s) failed: %s", path, dev,
             line[0] ? line : "no output written");
  return -1;
}

int mg_plot_write(const char* path, const mgPlotSpec* spec, int nseries,
                  const mgPlotSeries* series, char* err, size_t errsz) {
  mgPlotPanel p = {*spec, nseries, series, NULL, 1};
  return mg_plot_write_panels(path, NULL, 1, &p, err, errsz);
}
