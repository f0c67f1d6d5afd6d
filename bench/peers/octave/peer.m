## Octave peer of a bench/peers case: integrate the case's model with ode15s
## or ode45 and write OUT/timeseries.csv (maglev's header style: t, the
## compared channels, then every state) and OUT/stats.txt.
##
##   octave --no-gui --norc -q -W peer.m CASE.mat METHOD OUT [RTOL ATOL]
##
## CASE.mat holds the model's constant arrays (python/peer.py --export-mat:
## mass matrix inverse, point maps, magnet and structure data); the
## right-hand sides below are this file's own, the same equations as
## python/models.py (docs/magnets.md, docs/structure-format.md).
1;
crash_dumps_octave_core (false);  # no octave-workspace file when killed (timeout)

## UM bogie: single_pole magnets (seed 004 eq. 29.1), skids, gravity
function dx = rhs_bogie (t, x, d)
  nd = d.nd;
  q = x(1:nd);  qd = x(nd+1:2*nd);
  I = x(2*nd+1:2:end);  Z = x(2*nd+2:2:end);
  S = d.S0 - d.Pa * q;
  Sd = -(d.Pa * qd);
  F = d.kap .* (I ./ S) .^ 2;
  Q = d.Qg + d.Pa' * F;
  pen = -d.s0_c - d.Pcn * q;
  if (any (pen > 0))
    penr = -(d.Pcn * qd);
    N = (pen > 0) .* max (d.k_c * pen + d.c_c * penr, 0);
    vx = d.Pcx * qd + d.veh_v;  vy = d.Pcy * qd;  vz = d.Pcz * qd;
    n = d.nrm;
    vn = vx * n(1) + vy * n(2) + vz * n(3);
    tx = vx - vn * n(1);  ty = vy - vn * n(2);  tz = vz - vn * n(3);
    fr = d.f_c * N ./ sqrt (tx .^ 2 + ty .^ 2 + tz .^ 2 + d.v_slip ^ 2);
    Q = Q + d.Pcx' * (N * n(1) - fr .* tx) + d.Pcy' * (N * n(2) - fr .* ty) ...
          + d.Pcz' * (N * n(3) - fr .* tz);
  endif
  qdd = d.Minv * Q;
  acc = d.Pa * qdd;
  U = min (max (d.U0 + d.Us .* (S - d.S0) + d.Uv .* Sd + d.Uis .* Z - d.Ua .* acc, ...
                -d.Umax), d.Umax);
  L = 2 * d.kap ./ S;
  dx = zeros (size (x));
  dx(1:nd) = qd;
  dx(nd+1:2*nd) = qdd;
  dx(2*nd+1:2:end) = (-d.R .* I + L .* I ./ S .* Sd + U) ./ L;
  dx(2*nd+2:2:end) = S - d.S0;
endfunction

## a spring_damper load crossing one span of sine modes (seed 001 eqs. 34-36)
function dx = rhs_modal (t, x, d)
  n = d.n;  nd = d.nd;  i0 = 2 * nd;
  s = d.v * t;
  if (s >= 0 && s <= d.L)
    sn = sin (d.kj * s);
  else
    sn = zeros (n, 1);
  endif
  Y = x(i0+1:i0+n);  V = x(i0+n+1:end);
  track = -(sn' * Y);
  if (nd)
    gap = d.S0 - x(1) + track;
  else
    gap = d.S0 + track;
  endif
  F = d.F0 + d.kp * (gap - d.S0);
  dx = zeros (size (x));
  if (nd)
    dx(1) = x(2);
    dx(2) = (-d.Mv * d.g + F) / d.Mv;
  endif
  dx(i0+1:i0+n) = V;
  dx(i0+n+1:end) = (F * sn - d.Cj .* V - d.Kj .* Y) / d.Mj;
endfunction

## cubic shape rows of the structure at chainages sp (FE girder tables)
function [P0, P1, P2, Py] = shapes (d, sp)
  e = min (max (lookup (d.nodes, sp), 1), d.ne);
  h = sp - d.nodes(e);
  on = (sp >= 0) & (sp <= d.Ls);
  c1 = d.Cz1(e,:);  c2 = d.Cz2(e,:);  c3 = d.Cz3(e,:);
  P0 = (d.Cz0(e,:) + h .* (c1 + h .* (c2 + h .* c3))) .* on;
  P1 = (c1 + h .* (2 * c2 + 3 * h .* c3)) .* on;
  P2 = (2 * c2 + 6 * h .* c3) .* on;
  Py = (d.Cy0(e,:) + h .* (d.Cy1(e,:) + h .* (d.Cy2(e,:) + h .* d.Cy3(e,:)))) .* on;
endfunction

## CME car: linear_ems units with observers (seed 000 eqs 2-7, 24-30),
## spring-dampers, gravity; optionally on the FE girder (monolithic)
function dx = rhs_cme (t, x, d)
  nd = d.nd;  im = 2 * nd;  ist = im + 5 * d.nu;  ns = d.ns;
  q = x(1:nd);  qd = x(nd+1:im);  z = x(im+1:ist);
  Di = z(1:5:end);
  he = zeros (d.npt, 1);  hde = he;
  he(1:2:end) = z(2:5:end);  he(2:2:end) = z(4:5:end);
  hde(1:2:end) = z(3:5:end);  hde(2:2:end) = z(5:5:end);
  gap = d.h0 - d.Pa * q;
  shift = d.Pl * q;
  if (ns > 0)
    Y = x(ist+1:ist+ns);  V = x(ist+ns+1:end);
    [P0, P1, P2, Py] = shapes (d, d.s0v + d.v * t + d.ptx);
    gap = gap - P0 * Y;
    shift = shift + Py * Y;
  endif
  fa = d.G0 + d.ki * kron (Di, [1; 1]) - d.kh * (gap - d.h0);
  fl = -d.ke * shift;
  Q = d.Q0 - d.Kc * q - d.Cc * qd + d.Pa' * fa + d.Pl' * fl;
  qdd = d.Minv * Q;
  acc = d.Pa * qdd;
  dx = zeros (size (x));
  dx(1:nd) = qd;
  dx(nd+1:im) = qdd;
  tacc = 0;
  if (ns > 0)
    A = d.Ms \ (P0' * fa + Py' * fl - d.Cs * V - d.Ks * Y);
    tacc = -(P2 * Y * d.v ^ 2 + 2 * d.v * (P1 * V) + P0 * A);
    dx(ist+1:ist+ns) = V;
    dx(ist+ns+1:end) = A;
  endif
  hm = 0.5 * (he(1:2:end) + he(2:2:end));
  hdm = 0.5 * (hde(1:2:end) + hde(2:2:end));
  am = 0.5 * (acc(1:2:end) + acc(2:2:end));
  dU = -d.ka * am + d.kv * hdm + d.kd * hm;
  err = (gap - d.h0) - he;
  dhe = hde + d.L1 * err;
  dhde = (tacc - acc) + d.L2 * err;
  dz = zeros (5 * d.nu, 1);
  dz(1:5:end) = d.i0 / d.h0 * hdm - d.R0 / d.L0 * Di + dU / d.L0;
  dz(2:5:end) = dhe(1:2:end);  dz(4:5:end) = dhe(2:2:end);
  dz(3:5:end) = dhde(1:2:end);  dz(5:5:end) = dhde(2:2:end);
  dx(im+1:ist) = dz;
endfunction

## output channels from the sampled states X (nt x nx)
function C = channels (d, t, X)
  switch (d.family)
    case "bogie"
      nd = d.nd;
      C.("frame.z") = X(:, d.iz);
      C.("LMagnet_L1.gap") = d.S0(1) - X(:, 1:nd) * d.Pa(1,:)';
      C.("LMagnet_L1.current") = X(:, 2*nd+1);
    case "modal"
      i0 = 2 * d.nd;
      C.("mid.z") = -X(:, i0+1:i0+d.n) * d.mid;
      C.("mid.vz") = -X(:, i0+d.n+1:end) * d.mid;
      if (d.nd)
        C.("mass.z") = X(:, 1);
      endif
    case "cme"
      nd = d.nd;  im = 2 * nd;  ist = im + 5 * d.nu;  ns = d.ns;
      C.("cabin.z") = X(:, d.izc);
      C.("ems1_1_1.current") = d.i0 + X(:, im+1);
      gap = d.h0 - X(:, 1:nd) * d.Pa(1,:)';
      if (ns > 0)
        Y = X(:, ist+1:ist+ns);
        P0 = shapes (d, d.s0v + d.v * t + d.ptx(1));
        gap = gap - sum (P0 .* Y, 2);
        for k = 1:numel (d.out_names)
          C.([strtrim(d.out_names{k}) ".z"]) = -Y * d.out_phi(k,:)';
        endfor
      endif
      C.("ems1_1_1.1.gap") = gap;
  endswitch
endfunction

args = argv ();
if (numel (args) < 3)
  error ("usage: peer.m CASE.mat METHOD OUT [RTOL ATOL]");
endif
d = load (args{1});
for [v, k] = d
  if (isinteger (v))
    d.(k) = double (v);
  endif
endfor
d.family = strtrim (d.family);
method = args{2};
out = args{3};
rtol = d.rtol;  atol = d.atol;
if (numel (args) >= 5)
  rtol = str2double (args{4});  atol = str2double (args{5});
endif
switch (d.family)
  case "bogie"
    f = @(t, x) rhs_bogie (t, x, d);
  case "modal"
    f = @(t, x) rhs_modal (t, x, d);
  case "cme"
    f = @(t, x) rhs_cme (t, x, d);
endswitch
opts = odeset ("RelTol", rtol, "AbsTol", atol);
if (d.max_step > 0)
  opts = odeset (opts, "MaxStep", d.max_step);
endif
if (strcmp (method, "ode15s"))
  ## the DAE form needs a consistent initial slope (default 0 fails)
  opts = odeset (opts, "InitialSlope", f (0, d.x0));
endif
tic;
[t, X] = feval (method, f, d.tout, d.x0, opts);
wall = toc;
if (numel (t) != numel (d.tout) || abs (t(end) - d.tout(end)) > 1e-9)
  error ("peer: %s stopped at t = %g", method, t(end));
endif
tic;
C = channels (d, t, X);
[~, ~] = mkdir (out);
fid = fopen ([out "/timeseries.csv.tmp"], "w");
fprintf (fid, "t[s]");
names = cellstr (d.ch_names);  keys = cellstr (d.ch_keys);
cols = t;
for k = 1:numel (names)
  fprintf (fid, ",%s[-]", strtrim (names{k}));
  cols = [cols, C.(strtrim (keys{k}))];
endfor
fprintf (fid, ",x%d[-]", 0:columns (X) - 1);
fprintf (fid, "\n");
cols = [cols, X];
fmt = [repmat("%.10g,", 1, columns (cols) - 1) "%.10g\n"];
fprintf (fid, fmt, cols');
fclose (fid);
rename ([out "/timeseries.csv.tmp"], [out "/timeseries.csv"]);
fid = fopen ([out "/stats.txt"], "w");
fprintf (fid, "method %s\nrtol %g\natol %g\nsolve_wall_s %.6f\nwrite_wall_s %.6f\nrows %d\n",
         method, rtol, atol, wall, toc, numel (t));
fclose (fid);
