"""The maglev models of bench/peers written out for SciPy: the same equations
as the model files (docs/model-format.md, docs/magnets.md,
docs/structure-format.md), transcribed by hand from the YAML.

Each builder returns a Model: the data (constant arrays, also exported to
Octave by export_mat), the initial state, the right-hand side rhs(t, x) and
the output channels as functions of the sampled states. State order is
maglev's: positions q, velocities q', magnet states (per unit), structure
displacements Y and velocities V (monolithic coupling)."""

import math
import os

import numpy as np

import mb

G = 9.81  # m/s^2, maglev's predefined g


class Model:
    def __init__(self, family, data, x0, rhs, channels):
        self.family, self.data, self.x0, self.rhs, self.channels = family, data, x0, rhs, channels


# ---------------------------------------------------------------- UM bogie
def bogie_6dof():
    """models/um/bogie_6dof.yaml: a 6-DOF frame with four rigidly attached
    magnet holders, 4 levitation + 4 guidance single_pole magnets (seed 004
    §29.6.2, eq. 29.1, PD + acceleration control), four skids with
    regularised Coulomb friction, gravity."""
    s0_l, Fz0, kappa_l, R_l = 0.010, 9319.5, 0.01, 1.0
    Ul_0 = R_l * s0_l * math.sqrt(Fz0 / kappa_l)
    Ul_s, Ul_v, Ul_is, Ul_a = 2000.0, 235.0, 0.0, 4.0
    s0_g, Fy0, kappa_g, R_g = 0.010, 5000.0, 0.0025, 1.0
    Ug_0 = R_g * s0_g * math.sqrt(Fy0 / kappa_g)
    Ug_s, Ug_v, Ug_is, Ug_a = 4000.0, 1000.0, 0.0, 2.0
    a_x, b_l, b_g = 1.25, 1.0, 1.2
    m_frame, m_holder, i_h = 3600.0, 50.0, 0.01
    m_total = m_frame + 4 * m_holder
    i_x = m_total * b_l**2 - 2 * m_holder * b_l**2 - 2 * m_holder * b_g**2
    i_y = m_total * a_x**2
    i_z = m_total * a_x**2 - 2 * m_holder * b_l**2 - 2 * m_holder * b_g**2
    s0_c, k_c, c_c, f_c = 0.004, 2e7, 2e5, 0.3
    z0 = -0.0005

    B = mb.Bodies()
    B.add("frame", m_frame, [i_x - 4 * i_h, i_y - 4 * i_h, i_z - 4 * i_h], initial={"z": z0})
    for nm, y in (("LMagnet_L", b_l), ("LMagnet_R", -b_l), ("GMagnet_L", b_g), ("GMagnet_R", -b_g)):
        B.add(nm, m_holder, [i_h] * 3, pos=[0, y, 0], parent="frame")
    B.compile()

    # magnets in file order: LMagnet_L1, L2, LMagnet_R1, R2, GMagnet_L1, L2, GMagnet_R1, R2
    rows, par = [], []
    for holder, axis, p in (("LMagnet_L", (0, 0, 1), "l"), ("LMagnet_R", (0, 0, 1), "l"),
                            ("GMagnet_L", (0, 1, 0), "g"), ("GMagnet_R", (0, -1, 0), "g")):
        for k in (1, 2):
            P, _ = B.point(holder, [(3 - 2 * k) * a_x, 0, 0])
            rows.append(np.asarray(axis, float) @ P)
            par.append((s0_l, kappa_l, R_l, Ul_0, Ul_s, Ul_v, Ul_is, Ul_a) if p == "l" else
                       (s0_g, kappa_g, R_g, Ug_0, Ug_s, Ug_v, Ug_is, Ug_a))
    Pa = np.array(rows)
    S0, kap, R, U0, Us, Uv, Uis, Ua = (np.array(c) for c in zip(*par))
    Umax = np.full(len(S0), np.inf)
    I0 = S0 * np.sqrt(np.r_[[Fz0] * 4, [Fy0] * 4] / kap)  # seed 004 §29.6.2: I0 = S0 sqrt(F0/kappa)

    cpts = [[a_x, b_l, 0], [a_x, -b_l, 0], [-a_x, b_l, 0], [-a_x, -b_l, 0]]
    Pc = np.array([B.point("frame", p)[0] for p in cpts])  # (4, 3, ndof)
    nrm = np.array([0.0, 0.0, 1.0])
    Pcn = np.einsum("i,kij->kj", nrm, Pc)
    Pcx, Pcy, Pcz = Pc[:, 0, :], Pc[:, 1, :], Pc[:, 2, :]
    v_slip, veh_v = 1e-3, 0.0

    nd = B.ndof
    Minv = np.linalg.inv(B.M)
    Qg = mb.gravity(B, G)
    x0 = np.zeros(2 * nd + 2 * len(S0))
    x0[:nd] = B.x0q
    x0[2 * nd::2] = I0
    nm = len(S0)

    def rhs(t, x):
        q, qd = x[:nd], x[nd:2 * nd]
        I, Z = x[2 * nd::2], x[2 * nd + 1::2]
        S = S0 - Pa @ q
        Sd = -(Pa @ qd)
        F = kap * (I / S) ** 2                      # seed 004 eq. (29.1)
        Q = Qg + Pa.T @ F
        # skids: N = k pen + c pen', >= 0, regularised Coulomb friction
        pen = -s0_c - Pcn @ q
        if (pen > 0).any():
            penr = -(Pcn @ qd)
            N = np.where(pen > 0, np.maximum(k_c * pen + c_c * penr, 0.0), 0.0)
            vx, vy, vz = Pcx @ qd + veh_v, Pcy @ qd, Pcz @ qd
            vn = vx * nrm[0] + vy * nrm[1] + vz * nrm[2]
            tx, ty, tz = vx - vn * nrm[0], vy - vn * nrm[1], vz - vn * nrm[2]
            sl = np.sqrt(tx * tx + ty * ty + tz * tz + v_slip * v_slip)
            fr = f_c * N / sl
            Q = Q + Pcx.T @ (N * nrm[0] - fr * tx) + Pcy.T @ (N * nrm[1] - fr * ty) \
                + Pcz.T @ (N * nrm[2] - fr * tz)
        qdd = Minv @ Q
        acc = Pa @ qdd
        U = np.clip(U0 + Us * (S - S0) + Uv * Sd + Uis * Z - Ua * acc, -Umax, Umax)
        L = 2 * kap / S                              # L I' = -R I + (L I/S) S' + U
        dx = np.empty_like(x)
        dx[:nd] = qd
        dx[nd:2 * nd] = qdd
        dx[2 * nd::2] = (-R * I + L * I / S * Sd + U) / L
        dx[2 * nd + 1::2] = S - S0
        return dx

    iz = B.dof_index("frame", "z")

    def channels(t, X):
        q = X[:nd]
        return {"frame.z": q[iz], "LMagnet_L1.gap": S0[0] - Pa[0] @ q,
                "LMagnet_L1.current": X[2 * nd]}

    data = dict(nd=nd, nm=nm, Minv=Minv, Qg=Qg, Pa=Pa, S0=S0, kap=kap, R=R, U0=U0, Us=Us, Uv=Uv,
                Uis=Uis, Ua=Ua, Umax=Umax, Pcn=Pcn, Pcx=Pcx, Pcy=Pcy, Pcz=Pcz, nrm=nrm,
                s0_c=s0_c, k_c=k_c, c_c=c_c, f_c=f_c, v_slip=v_slip, veh_v=veh_v, iz=iz + 1)
    return Model("bogie", data, x0, rhs, channels)


# ------------------------------------------------- modal span, moving load
def modal_span(nmodes, L, EI, gamma, v, body_mass, kp, F0, S0, zeta=0.0):
    """A load on a spring_damper "magnet" (F = F0 + kp (S - S0), cp = 0)
    crossing one simply supported span of sine modes (seed 001 eqs. 34-36:
    generalised mass gamma L/2, stiffness EI (j pi/L)^4 L/2, force F sin(j pi s/L)
    for 0 <= s <= L). body_mass: the sprung mass (DOF z, gravity), or None for
    a body without DOF (a constant moving force)."""
    j = np.arange(1, nmodes + 1)
    kj = j * np.pi / L
    Mj = 0.5 * gamma * L
    Kj = 0.5 * EI * kj**4 * L
    Cj = 2 * zeta * np.sqrt(Kj / Mj) * Mj
    nd = 1 if body_mass else 0
    i0 = 2 * nd
    n = nmodes
    mid = np.sin(kj * L / 2)
    x0 = np.zeros(2 * nd + 2 * n)
    Mv = body_mass or 0.0

    def rhs(t, x):
        s = v * t
        if 0.0 <= s <= L:
            sn = np.sin(kj * s)
            ds = kj * np.cos(kj * s)
        else:
            sn = ds = np.zeros(n)
        Y, V = x[i0:i0 + n], x[i0 + n:]
        track = -(sn @ Y)                       # structure z down -> track z up
        if nd:
            gap = S0 - x[0] + track
        else:
            gap = S0 + track
        F = F0 + kp * (gap - S0)
        dx = np.empty_like(x)
        if nd:
            dx[0] = x[1]
            dx[1] = (-Mv * G + F) / Mv
        dx[i0:i0 + n] = V
        dx[i0 + n:] = (F * sn - Cj * V - Kj * Y) / Mj
        return dx

    def channels(t, X):
        out = {"mid.z": -(mid @ X[i0:i0 + n]), "mid.vz": -(mid @ X[i0 + n:])}
        if nd:
            out["mass.z"] = X[0]
        return out

    data = dict(nd=nd, n=n, kj=kj, Mj=Mj, Kj=Kj, Cj=Cj, L=L, v=v, S0=S0, F0=F0, kp=kp, Mv=Mv,
                g=G, mid=mid)
    return Model("modal", data, x0, rhs, channels)


def sprung_mass_biggs(modes):
    """models/validation/sprung_mass_biggs.yaml (Yang, Yau & Wu 2004, §2)."""
    L, E, I, m, Mv, kv = 25.0, 2.87e9, 2.9, 2303.0, 5750.0, 1595e3
    return modal_span(modes, L, E * I, m, 100 / 3.6, Mv, kv, Mv * G, 0.5)


def moving_force(alpha=0.5, modes=20):
    """models/validation/moving_force_a050.yaml (Fryba 1972, ch. 1)."""
    L, E, I, m = 25.0, 2.87e9, 2.9, 2303.0
    v = alpha * (np.pi / L) * math.sqrt(E * I / m)
    return modal_span(modes, L, E * I, m, v, None, 0.0, 5750 * G, 0.01)


# --------------------------------------------------------------- CME car
def cme_car(z0_c=0.0, v=27.78, x0=0.0, structure=None):
    """models/cme/car.yaml: seed 000 Table 1 car, a cabin on 10 bogies (5 DOF
    each, 55 DOF), 20 linear_ems units of 2 magnets with observers (eqs 2-7,
    24-30 as in docs/magnets.md), 210 states. structure: None (rigid
    guideway) or the exported FE girder (load_structure) with the line the
    car runs on; then the 2 x nsd structure states follow (monolithic)."""
    m_c, m_b = 23292.0, 846.0
    J_c, J_b = [66800.0, 210000.0, 193000.0], [963.0, 1800.0, 268.0]
    k_cx, k_cy, k_cz, c_cx, c_cy, c_cz = 9.0e5, 1.4e5, 6000.0, 5.0e4, 7.0e4, 4000.0
    k_by, k_bz, c_by, c_bz = 4.0e8, 4300.0, 1.0e6, 2100.0
    mu0, A0, N0, R0, h0, d0 = 4 * math.pi * 1e-7, 0.383, 660.0, 1.6, 0.010, 0.164
    G0 = (m_c / 40 + m_b / 4) * G
    ka, kv, kd, L1, L2 = 240.0, 1.3e4, 1.6e5, 280.0, 4.0e4
    l_mag = 2.6
    x_mag1, x_mag2 = l_mag / 8, 3 * l_mag / 8
    p_mod = (41 / 6 - x_mag2) / 2
    b_rail, z_b, z_c, a_as, z_as, a_arb, c_arb, z_arb = 1.0, -0.10, 1.30, 1.1, 0.35, 0.65, 0.5, -0.15
    dofs = ["y", "z", "roll", "pitch", "yaw"]

    B = mb.Bodies()
    B.add("cabin", m_c, J_c, pos=[0, 0, z_c], dof=dofs, initial={"z": z0_c})
    for j in range(1, 6):
        for s in (1, 2):
            B.add(f"bogie{j}_{s}", m_b, J_b, pos=[(3 - j) * p_mod, (3 - 2 * s) * b_rail, z_b], dof=dofs)
    B.compile()

    sec = dict(k=(k_cx, k_cz, k_cy), c=(c_cx, c_cz, c_cy), f0=(0, 0, m_c * G / 20))
    slide = dict(k=(0, 0, k_cy), c=(0, 0, c_cy), f0=(0, 0, m_c * G / 20))
    conns = []
    for o in (1, 2, 3):          # fixed{2o-1}_{s}_{s}
        for s in (1, 2):
            conns.append(dict(body1=f"bogie{2*o-1}_{s}", body2="cabin",
                              point=((4 - 2 * o) * p_mod + (3 - 2 * s) * a_as, (3 - 2 * s) * b_rail, z_as), **sec))
    for t in (1, 2):             # fixed{2t}_{t}_{3-t}
        conns.append(dict(body1=f"bogie{2*t}_{t}", body2="cabin",
                          point=((3 - 2 * t) * p_mod + (2 * t - 3) * a_as, (3 - 2 * t) * b_rail, z_as), **sec))
    for o in (1, 2, 3):          # slide{2o-1}_{s}_{3-s}
        for s in (1, 2):
            conns.append(dict(body1=f"bogie{2*o-1}_{s}", body2="cabin",
                              point=((4 - 2 * o) * p_mod - (3 - 2 * s) * a_as, (3 - 2 * s) * b_rail, z_as), **slide))
    for t in (1, 2):             # slide{2t}_{t}_{t}
        conns.append(dict(body1=f"bogie{2*t}_{t}", body2="cabin",
                          point=((3 - 2 * t) * p_mod + (3 - 2 * t) * a_as, (3 - 2 * t) * b_rail, z_as), **slide))
    for t in (1, 2):             # slide{2t}_{3-t}_{n}
        for n in (1, 2):
            conns.append(dict(body1=f"bogie{2*t}_{3-t}", body2="cabin",
                              point=((3 - 2 * t) * p_mod + (3 - 2 * n) * a_as, (2 * t - 3) * b_rail, z_as), **slide))
    for j in range(1, 6):        # anti-roll beams arb{j}_{k}_{c}
        for k in (1, 2):
            for c in (1, 2):
                conns.append(dict(body1=f"bogie{j}_1", body2=f"bogie{j}_2",
                                  point=((3 - j) * p_mod + (3 - 2 * k) * a_arb, (3 - 2 * c) * c_arb, z_arb),
                                  k=(0, k_bz, k_by), c=(0, c_bz, c_by)))
    Kc, Cc, Q0 = mb.spring_dampers(B, conns)
    Q0 = Q0 + mb.gravity(B, G)

    # magnets ems{j}_{s}_{u}: points (outer, inner) at the pole-face level
    Pa, Pl, ptx = [], [], []
    for j in range(1, 6):
        for s in (1, 2):
            for u in (1, 2):
                body = f"bogie{j}_{s}"
                for xm in (x_mag2, x_mag1):
                    p = [(3 - 2 * u) * xm, 0, -z_b]
                    P, _ = B.point(body, p)
                    Pa.append(P[2])                  # axis z
                    Pl.append(P[1])                  # lateral y
                    ptx.append(B.pos[B.index(body)][0] + p[0])
    Pa, Pl, ptx = np.array(Pa), np.array(Pl), np.array(ptx)
    nu, npt = 20, 40
    c0 = mu0 * A0 * N0**2
    i0 = 2 * h0 * math.sqrt(G0 / c0)                 # eq. (3)
    ki = c0 * i0 / (2 * h0**2)                       # eq. (4)
    kh = c0 * i0**2 / (2 * h0**3)
    L0 = c0 / (2 * h0)                               # eq. (6)
    ke = 2 * G0 / (math.pi * d0)                     # eq. (7)

    nd = B.ndof
    Minv = np.linalg.inv(B.M)
    im = 2 * nd
    nz = nu * 5
    ist = im + nz
    ns = structure["n"] if structure else 0
    x0s = np.zeros(ist + 2 * ns)
    x0s[:nd] = B.x0q

    st = structure
    if st:
        nodes, Ls, ne = st["nodes"], st["length"], st["nelem"]
        Cz, Cy = st["cz"], st["cy"]                  # (4, ne, ns) per line of the car
        Ms_inv, Cs, Ks = st["Minv"], st["C"], st["K"]
        diag = st["diag"]
        if diag:
            Msd, Csd, Ksd = 1 / np.diag(st["M"]), np.diag(Cs), np.diag(Ks)

    def rhs(t, x):
        q, qd = x[:nd], x[nd:im]
        z = x[im:ist]
        Di, he, hde = z[0::5], np.empty(npt), np.empty(npt)
        he[0::2], he[1::2] = z[1::5], z[3::5]
        hde[0::2], hde[1::2] = z[2::5], z[4::5]
        gap = h0 - Pa @ q
        shift = Pl @ q
        if st:
            Y, V = x[ist:ist + ns], x[ist + ns:]
            sp = x0 + v * t + ptx
            e = np.clip(np.searchsorted(nodes, sp, "right") - 1, 0, ne - 1)
            dx = sp - nodes[e]
            on = ((sp >= 0) & (sp <= Ls))[:, None]
            c0z, c1z, c2z, c3z = Cz[0][e], Cz[1][e], Cz[2][e], Cz[3][e]
            Pz0 = np.where(on, c0z + dx[:, None] * (c1z + dx[:, None] * (c2z + dx[:, None] * c3z)), 0.0)
            Pz1 = np.where(on, c1z + dx[:, None] * (2 * c2z + 3 * dx[:, None] * c3z), 0.0)
            Pz2 = np.where(on, 2 * c2z + 6 * dx[:, None] * c3z, 0.0)
            c0y, c1y, c2y, c3y = Cy[0][e], Cy[1][e], Cy[2][e], Cy[3][e]
            Py0 = np.where(on, c0y + dx[:, None] * (c1y + dx[:, None] * (c2y + dx[:, None] * c3y)), 0.0)
            # structure axes z down, y right; track axes z up, y left
            gap = gap - Pz0 @ Y
            shift = shift + Py0 @ Y
        fa = G0 + ki * np.repeat(Di, 2) - kh * (gap - h0)        # eq. (4)
        fl = -ke * shift                                          # eq. (7)
        Q = Q0 - Kc @ q - Cc @ qd + Pa.T @ fa + Pl.T @ fl
        qdd = Minv @ Q
        acc = Pa @ qdd
        dx_ = np.empty_like(x)
        dx_[:nd] = qd
        dx_[nd:im] = qdd
        tacc = 0.0
        if st:
            f = Pz0.T @ fa + Py0.T @ fl
            if diag:
                A = Msd * (f - Csd * V - Ksd * Y)
            else:
                A = Ms_inv @ (f - Cs @ V - Ks @ Y)
            # seed 000 eqs 46-47: rail acceleration seen by the moving point
            tacc = -(Pz2 @ Y * v * v + 2 * v * (Pz1 @ V) + Pz0 @ A)
            dx_[ist:ist + ns] = V
            dx_[ist + ns:] = A
        hm = 0.5 * (he[0::2] + he[1::2])
        hdm = 0.5 * (hde[0::2] + hde[1::2])
        am = 0.5 * (acc[0::2] + acc[1::2])
        dU = -ka * am + kv * hdm + kd * hm                        # eq. (24), docs/magnets.md signs
        dz = np.empty(nz)
        dz[0::5] = i0 / h0 * hdm - R0 / L0 * Di + dU / L0         # eqs (5), (26)
        err = (gap - h0) - he                                     # observer, eqs (29)-(30)
        dhe = hde + L1 * err
        dhde = (tacc - acc) + L2 * err
        dz[1::5], dz[3::5] = dhe[0::2], dhe[1::2]
        dz[2::5], dz[4::5] = dhde[0::2], dhde[1::2]
        dx_[im:ist] = dz
        return dx_

    izc = B.dof_index("cabin", "z")

    def channels(t, X):
        q = X[:nd]
        gap = h0 - Pa[0] @ q
        out = {"cabin.z": q[izc], "ems1_1_1.current": i0 + X[im]}
        if st:
            sp = x0 + v * t + ptx[0]
            for name, phi_o in st["out_phi"].items():
                out[name + ".z"] = -(phi_o @ X[ist:ist + ns])
            e = np.clip(np.searchsorted(nodes, sp, "right") - 1, 0, ne - 1)
            dxx = sp - nodes[e]
            phi = Cz[0][e] + dxx[:, None] * (Cz[1][e] + dxx[:, None] * (Cz[2][e] + dxx[:, None] * Cz[3][e]))
            on = (sp >= 0) & (sp <= Ls)
            gap = gap - np.where(on, np.einsum("ij,ji->i", phi, X[ist:ist + ns]), 0.0)
        out["ems1_1_1.1.gap"] = gap
        return out

    data = dict(nd=nd, npt=npt, nu=nu, Minv=Minv, Kc=Kc, Cc=Cc, Q0=Q0, Pa=Pa, Pl=Pl, ptx=ptx,
                h0=h0, G0=G0, ki=ki, kh=kh, ke=ke, i0=i0, L0=L0, R0=R0, ka=ka, kv=kv, kd=kd,
                L1=L1, L2=L2, v=v, s0v=x0, ns=ns, izc=izc + 1)
    if st:
        data.update(nodes=nodes, Ls=Ls, ne=ne, Cz0=Cz[0], Cz1=Cz[1], Cz2=Cz[2], Cz3=Cz[3],
                    Cy0=Cy[0], Cy1=Cy[1], Cy2=Cy[2], Cy3=Cy[3], Ms=st["M"], Cs=st["C"],
                    Ks=st["K"], out_names=list(st["out_phi"]),
                    out_phi=np.array(list(st["out_phi"].values())))
    return Model("cme", data, x0s, rhs, channels)


def load_structure(d, line, out_names):
    """The FE girder exported by peers_export_structure into directory d:
    M, C, K, element ends and the cubic shape tables of `line`, plus the
    vertical shape vectors of the output points `out_names` (on their own
    lines)."""
    n, nl, ne, length = np.loadtxt(os.path.join(d, "info.txt"))
    n, ne = int(n), int(ne)
    lines = [ln.split() for ln in open(os.path.join(d, "lines.txt"))]
    k = [ln[0] for ln in lines].index(line)
    nodes = np.loadtxt(os.path.join(d, "nodes.txt"))

    def table(name):
        T = np.loadtxt(os.path.join(d, name)).reshape(ne, 4, n)
        return np.ascontiguousarray(T.transpose(1, 0, 2))     # (4, ne, ns)

    M, C, K = (np.loadtxt(os.path.join(d, f)).reshape(n, n) for f in ("M.txt", "C.txt", "K.txt"))
    outs = [ln.split() for ln in open(os.path.join(d, "outputs.txt"))]
    out_phi = {}
    for name in out_names:
        o = [x for x in outs if x[0] == name][0]
        To = table(f"line{int(o[1])}_z.txt")
        so = float(o[2])
        eo = min(max(int(np.searchsorted(nodes, so, "right")) - 1, 0), ne - 1)
        dx = so - nodes[eo]
        out_phi[name] = To[0][eo] + dx * (To[1][eo] + dx * (To[2][eo] + dx * To[3][eo]))
    diag = not (np.any(M - np.diag(np.diag(M))) or np.any(C - np.diag(np.diag(C)))
                or np.any(K - np.diag(np.diag(K))))
    return dict(n=n, nelem=ne, length=float(length), nodes=nodes, cz=table(f"line{k}_z.txt"),
                cy=table(f"line{k}_y.txt"), M=M, C=C, K=K, Minv=np.linalg.inv(M), diag=diag,
                out_phi=out_phi)
