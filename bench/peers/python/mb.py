"""Small-rotation rigid multibody kinematics, as a SciPy user would write it
for maglev's vehicle models (docs/model-format.md): bodies with free
coordinates among (x, y, z, roll, pitch, yaw) about their CG, rigid
attachments merging a body into its parent, points mapped linearly to the
coordinates (u = t + theta x d), a constant generalised mass matrix, and
linear spring-dampers assembled into constant matrices.

Coordinates are numbered like maglev's (root bodies in body order, then
their free axes in the order x y z roll pitch yaw), so that the state
vectors of the peers and of maglev can be compared entry by entry."""

import numpy as np

AXES = ("x", "y", "z", "roll", "pitch", "yaw")


def offset_matrix(d):
    """A(d) = [[I, -skew(d)], [0, I]]: motion of a point offset by d from the
    CG under a small rotation theta is t + theta x d = t - skew(d) theta."""
    A = np.eye(6)
    A[0, 4], A[0, 5] = d[2], -d[1]
    A[1, 3], A[1, 5] = -d[2], d[0]
    A[2, 3], A[2, 4] = d[1], -d[0]
    return A


class Bodies:
    """Bodies, rigid attachments and point maps (call compile() after adding)."""

    def __init__(self):
        self.name, self.mass, self.inertia, self.pos = [], [], [], []
        self.free, self.parent, self.q0 = [], [], []

    def add(self, name, mass, inertia, pos=(0, 0, 0), dof="all", parent=None, initial=None):
        """Add a body; dof = 'all', 'none' or a list of axis names; parent =
        name of the body it is rigidly attached to (then it has no own DOF)."""
        self.name.append(name)
        self.mass.append(float(mass))
        self.inertia.append(np.array(inertia, float))
        self.pos.append(np.array(pos, float))
        if parent is not None or dof == "none":
            free = []
        elif dof == "all":
            free = list(range(6))
        else:
            free = [AXES.index(a) for a in dof]
        self.free.append(free)
        self.parent.append(parent)
        q0 = np.zeros(6)
        for k, v in (initial or {}).items():
            q0[AXES.index(k)] = v
        self.q0.append(q0)

    def index(self, name):
        return self.name.index(name)

    def compile(self):
        nb = len(self.name)
        self.root_dof = -np.ones((nb, 6), int)
        n = 0
        for b in range(nb):
            if self.parent[b] is None:
                for a in self.free[b]:
                    self.root_dof[b, a] = n
                    n += 1
        self.ndof = n
        # G[b] (6 x ndof): body b's CG motion (translation, rotation) in coordinates
        self.G = [None] * nb
        done = 0
        while done < nb:
            for b in range(nb):
                if self.G[b] is not None:
                    continue
                if self.parent[b] is None:
                    G = np.zeros((6, n))
                    for a in range(6):
                        if self.root_dof[b, a] >= 0:
                            G[a, self.root_dof[b, a]] = 1.0
                    self.G[b] = G
                    done += 1
                else:
                    p = self.index(self.parent[b])
                    if self.G[p] is not None:
                        self.G[b] = offset_matrix(self.pos[b] - self.pos[p]) @ self.G[p]
                        done += 1
        M = np.zeros((n, n))
        for b in range(nb):
            D = np.diag(np.r_[[self.mass[b]] * 3, self.inertia[b]])
            M += self.G[b].T @ D @ self.G[b]
        self.M = M
        self.x0q = np.zeros(n)
        for b in range(nb):
            for a in range(6):
                if self.root_dof[b, a] >= 0:
                    self.x0q[self.root_dof[b, a]] = self.q0[b][a]
        return self

    def point(self, body, p):
        """(P, R), each 3 x ndof: translation and rotation of point p (body
        frame, from the CG) of `body` (None: the track, all zero)."""
        if body is None:
            return np.zeros((3, self.ndof)), np.zeros((3, self.ndof))
        PT = offset_matrix(np.asarray(p, float)) @ self.G[self.index(body)]
        return PT[:3], PT[3:]

    def dof_index(self, body, axis):
        return int(self.root_dof[self.index(body), AXES.index(axis)])


def spring_dampers(bodies, conns):
    """Constant matrices of linear spring-dampers: Q = Q0 - Kc q - Cc q'.
    conns: dicts with body1 (None = track), body2, point (vehicle frame),
    k, c (3), kr, cr (3), preload f0 (3): F on body2 = f0 - k d - c d'."""
    n = bodies.ndof
    Kc, Cc, Q0 = np.zeros((n, n)), np.zeros((n, n)), np.zeros(n)
    for cn in conns:
        pt = np.asarray(cn["point"], float)
        pos1 = bodies.pos[bodies.index(cn["body1"])] if cn["body1"] else np.zeros(3)
        pos2 = bodies.pos[bodies.index(cn["body2"])]
        P1, R1 = bodies.point(cn["body1"], pt - pos1)
        P2, R2 = bodies.point(cn["body2"], pt - pos2)
        D, Dr = P2 - P1, R2 - R1
        k, c = np.asarray(cn.get("k", (0, 0, 0)), float), np.asarray(cn.get("c", (0, 0, 0)), float)
        kr, cr = np.asarray(cn.get("kr", (0, 0, 0)), float), np.asarray(cn.get("cr", (0, 0, 0)), float)
        Kc += D.T @ (k[:, None] * D) + Dr.T @ (kr[:, None] * Dr)
        Cc += D.T @ (c[:, None] * D) + Dr.T @ (cr[:, None] * Dr)
        Q0 += D.T @ np.asarray(cn.get("f0", (0, 0, 0)), float)
    return Kc, Cc, Q0


def gravity(bodies, g):
    """Generalised gravity forces (straight level track: -m g along z)."""
    Q = np.zeros(bodies.ndof)
    for b in range(len(bodies.name)):
        Q += bodies.G[b][:3].T @ np.array([0.0, 0.0, -bodies.mass[b] * g])
    return Q
