#!/usr/bin/env python3
"""Generate the PERA robot description: assets/pera/pera.urdf, its meshes and README.

    python3 tools/make_pera_assets.py            # writes into assets/pera/ of this repository
    python3 tools/make_pera_assets.py OUT_DIR    # writes into OUT_DIR instead

Python 3 standard library only. The output is deterministic: running the tool twice gives
byte-identical files (no timestamps; floats are written with repr(), the shortest string that
reads back to the same double; mesh vertices are float32, the precision of binary STL).

Model (design document, section "The PERA models"): z up, the arm hangs along -z at q = 0.

    base_link --shoulder_pitch (Ry(q1), at the shoulder point = base origin)--> shoulder_housing
              --shoulder_yaw   (Rz(q2), same point, z = upper-arm long axis)--> upper_arm
              --elbow_pitch    (Ry(q3), at (0,0,-L1) in the upper-arm frame)--> forearm
              --tool0_joint    (fixed,  at (0,0,-L2) in the forearm frame)----> tool0

L1 = 0.32 m, L2 = 0.48 m. Torque limits 18.77, 3.32, 7.72 N m.

Mass properties (the single source of truth is the paper's Table 1 and its potential V):
  upper_arm: m = 2.9 kg, COM (0, 0, -L1/3) in its joint frame;
  forearm (incl. hand): m = 1.0 kg, COM (0, 0, -L2/3) from the elbow;
  shoulder_housing: 0.2 kg (not part of the paper's 2.9 kg), COM exactly at the shoulder point,
  so it adds nothing to the gravity torque; base_link: fixed, aluminium (2700 kg/m^3).
With these, the URDF's gravity potential equals the paper's
  V = -(m1/3 + m2) g L1 cos q1 + (1/3) m2 g L2 (cos q2 sin q1 sin q3 - cos q1 cos q3).

Method.
  1. Each link is a few solid parts (prisms over convex polygons: cylinders, boxes, D-shaped
     plates; and tubes), each a closed, outward-oriented triangle mesh in the link frame. Circles
     are tessellated from one quadrant table mirrored exactly, so every part is exactly symmetric
     (after rounding to float32) about the link's long axis where the design is symmetric.
  2. Vertices are rounded to float32 first, so the mass properties below are those of exactly the
     triangles written to the STL files.
  3. For every part, volume, first and second moments are computed from its triangles with the
     divergence theorem (signed tetrahedra; D. Eberly, "Polyhedral Mass Properties (Revisited)",
     2002, the same integrals as B. Mirtich, "Fast and Accurate Computation of Polyhedral Mass
     Properties", 1996). The part's own (mesh) COM therefore includes tessellation effects.
  4. Parts belong to two density groups per moving link (e.g. motor / structure). The two
     densities solve the 2x2 linear system  sum rho_g V_g = m,  sum rho_g (V z)_g = m z_COM
     with the mesh volumes and mesh first moments, so mass and COM are exact to round-off. Both
     densities must come out positive. The x, y first moments vanish by symmetry (checked to
     1e-12 and written as exactly 0).
  5. The link inertia is sum_p rho_p (second-moment tensor of part p about the link origin),
     shifted to the declared COM with the parallel-axis theorem, written as the full tensor
     (ixx iyy izz ixy ixz iyz, link-frame axes, URDF sign convention I_xy = -int rho x y).
     Products of inertia vanish by symmetry; residuals below 1e-15 of the largest moment are
     written as 0 (the printed table shows the raw residuals).
  6. Self-checks: each part mesh is closed and consistently oriented (every directed edge has
     exactly one reverse), with positive volume; link mass and COM match to 1e-12; the inertia is
     symmetric positive definite and its principal moments satisfy the triangle inequality.

Each link's visual and collision mesh is one binary STL, the union of its parts (parts touch,
they do not overlap), vertices in the link frame in metres, referenced relative to the URDF
("meshes/upper_arm.stl"), so the visual origin is the identity.
"""

import math
import os
import struct
import sys

L1 = 0.32
L2 = 0.48
G = 9.81
M_UPPER = 2.9
M_FORE = 1.0
M_SHOULDER = 0.2
RHO_BASE = 2700.0
EFFORT = (18.77, 3.32, 7.72)
VELOCITY = 10.0
# q1, q2: a full turn. q3: +-2.8 rad keeps the folded forearm clear of the shoulder housing
# (at +-3 rad its tube would touch it); the paper's circle needs q3 in [1.14, 2.0].
LIMITS = ((-math.pi, math.pi), (-math.pi, math.pi), (-2.8, 2.8))

SEGMENTS = 64  # per full circle (a multiple of 8)


# ----------------------------------------------------------------------------------------------
# Geometry
# ----------------------------------------------------------------------------------------------

def f32(x):
    """Round to the nearest float32 (the precision of binary STL)."""
    return struct.unpack('<f', struct.pack('<f', x))[0]


def quadrant(k):
    """(cos, sin) of j*(pi/2)/k for j = 0..k, exactly mirrored: c[j] == s[k-j]."""
    assert k % 2 == 0
    cs = [None] * (k + 1)
    for j in range(k // 2):
        a = j * (math.pi / 2) / k
        c, s = (1.0, 0.0) if j == 0 else (math.cos(a), math.sin(a))
        cs[j] = (c, s)
        cs[k - j] = (s, c)
    h = math.sqrt(0.5)
    cs[k // 2] = (h, h)
    return cs


def circle(r, n=SEGMENTS):
    """n points CCW on a circle of radius r about the origin, exactly symmetric in both axes."""
    k = n // 4
    q = quadrant(k)
    pts = []
    for quad in range(4):
        for j in range(k):
            c, s = q[j]
            x, y = r * c, r * s
            for _ in range(quad):
                x, y = -y, x
            pts.append((x, y))
    return pts


def d_profile(half_width, r, u_flat, sign, n=SEGMENTS):
    """Convex 'D' in the (u, v) plane: a half disc of radius r about (0, 0) on the side of u of
    the given sign (+1: u >= 0), closed by a rectangle out to u = u_flat (on the other side),
    |v| <= half_width (= r). Exactly symmetric in v."""
    assert half_width == r
    k = n // 4
    q = quadrant(k)
    # half circle from v = -r through u = sign*r to v = +r
    arc = [(sign * c * r, -s * r) for (c, s) in reversed(q)] + \
          [(sign * c * r, s * r) for (c, s) in q[1:]]
    return arc + [(u_flat, r), (u_flat, -r)]


def rect(u0, u1, v0, v1):
    return [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]


def to_xyz(axis, u, v, w):
    """Right-handed (u, v, w) frames with w along the given axis."""
    if axis == 'z':
        return (u, v, w)
    if axis == 'y':    # u = z, v = x, w = y  (z x x = y)
        return (v, w, u)
    if axis == 'x':    # u = y, v = z, w = x  (y x z = x)
        return (w, u, v)
    raise ValueError(axis)


def signed_area(poly):
    a = 0.0
    for i in range(len(poly)):
        (x0, y0), (x1, y1) = poly[i], poly[(i + 1) % len(poly)]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def quantize(tris):
    return [tuple(tuple(f32(c) for c in v) for v in t) for t in tris]


def prism(poly, axis, w0, w1, offset=(0.0, 0.0, 0.0)):
    """Closed solid: convex polygon poly in (u, v), extruded along axis from w0 to w1."""
    if signed_area(poly) < 0:
        poly = list(reversed(poly))
    ox, oy, oz = offset

    def p(uv, w):
        x, y, z = to_xyz(axis, uv[0], uv[1], w)
        return (x + ox, y + oy, z + oz)

    n = len(poly)
    tris = []
    for i in range(1, n - 1):                      # caps (fans; the polygon is convex)
        tris.append((p(poly[0], w1), p(poly[i], w1), p(poly[i + 1], w1)))
        tris.append((p(poly[0], w0), p(poly[i + 1], w0), p(poly[i], w0)))
    for i in range(n):                             # sides
        a, b = poly[i], poly[(i + 1) % n]
        tris.append((p(a, w0), p(b, w0), p(b, w1)))
        tris.append((p(a, w0), p(b, w1), p(a, w1)))
    return quantize(tris)


def cylinder(r, axis, w0, w1, offset=(0.0, 0.0, 0.0)):
    return prism(circle(r), axis, w0, w1, offset)


def box(x0, x1, y0, y1, z0, z1):
    return prism(rect(x0, x1, y0, y1), 'z', z0, z1)


def tube(r_in, r_out, axis, w0, w1, offset=(0.0, 0.0, 0.0)):
    """Closed hollow cylinder (annular prism)."""
    ox, oy, oz = offset

    def p(uv, w):
        x, y, z = to_xyz(axis, uv[0], uv[1], w)
        return (x + ox, y + oy, z + oz)

    out, inn = circle(r_out), circle(r_in)
    n = len(out)
    tris = []
    for i in range(n):
        j = (i + 1) % n
        tris.append((p(out[i], w0), p(out[j], w0), p(out[j], w1)))      # outer wall
        tris.append((p(out[i], w0), p(out[j], w1), p(out[i], w1)))
        tris.append((p(inn[i], w0), p(inn[j], w1), p(inn[j], w0)))      # inner wall (faces in)
        tris.append((p(inn[i], w0), p(inn[i], w1), p(inn[j], w1)))
        tris.append((p(out[i], w1), p(out[j], w1), p(inn[j], w1)))      # top annulus (+w)
        tris.append((p(out[i], w1), p(inn[j], w1), p(inn[i], w1)))
        tris.append((p(out[i], w0), p(inn[j], w0), p(out[j], w0)))      # bottom annulus (-w)
        tris.append((p(out[i], w0), p(inn[i], w0), p(inn[j], w0)))
    return quantize(tris)


# ----------------------------------------------------------------------------------------------
# Polyhedral mass properties (Eberly 2002 / Mirtich 1996), unit density
# ----------------------------------------------------------------------------------------------

def _sub(w0, w1, w2):
    t0 = w0 + w1
    f1 = t0 + w2
    t1 = w0 * w0
    t2 = t1 + w1 * t0
    f2 = t2 + w2 * f1
    f3 = w0 * t1 + w1 * t2 + w2 * f2
    g0 = f2 + w0 * (f1 + w0)
    g1 = f2 + w1 * (f1 + w1)
    g2 = f2 + w2 * (f1 + w2)
    return f1, f2, f3, g0, g1, g2


def moments(tris):
    """Integrals over the solid of 1, x, y, z, xx, yy, zz, xy, yz, zx (unit density)."""
    s = [0.0] * 10
    for (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) in tris:
        a1, b1, c1 = x1 - x0, y1 - y0, z1 - z0
        a2, b2, c2 = x2 - x0, y2 - y0, z2 - z0
        d0 = b1 * c2 - b2 * c1
        d1 = a2 * c1 - a1 * c2
        d2 = a1 * b2 - a2 * b1
        f1x, f2x, f3x, g0x, g1x, g2x = _sub(x0, x1, x2)
        _, f2y, f3y, g0y, g1y, g2y = _sub(y0, y1, y2)
        _, f2z, f3z, g0z, g1z, g2z = _sub(z0, z1, z2)
        s[0] += d0 * f1x
        s[1] += d0 * f2x
        s[2] += d1 * f2y
        s[3] += d2 * f2z
        s[4] += d0 * f3x
        s[5] += d1 * f3y
        s[6] += d2 * f3z
        s[7] += d0 * (y0 * g0x + y1 * g1x + y2 * g2x)
        s[8] += d1 * (z0 * g0y + z1 * g1y + z2 * g2y)
        s[9] += d2 * (x0 * g0z + x1 * g1z + x2 * g2z)
    k = (1 / 6, 1 / 24, 1 / 24, 1 / 24, 1 / 60, 1 / 60, 1 / 60, 1 / 120, 1 / 120, 1 / 120)
    return [a * b for a, b in zip(s, k)]


def check_closed(name, tris):
    """Every directed edge must appear once and its reverse once: closed, consistently wound."""
    edges = {}
    for t in tris:
        for i in range(3):
            e = (t[i], t[(i + 1) % 3])
            edges[e] = edges.get(e, 0) + 1
    for (a, b), cnt in edges.items():
        assert cnt == 1 and edges.get((b, a), 0) == 1, 'part %s: mesh not closed/oriented' % name
    for t in tris:
        assert t[0] != t[1] and t[1] != t[2] and t[0] != t[2], 'part %s: degenerate' % name


# ----------------------------------------------------------------------------------------------
# Small linear algebra
# ----------------------------------------------------------------------------------------------

def sym_eigenvalues(a):
    """Eigenvalues of a symmetric 3x3 matrix (cyclic Jacobi)."""
    m = [row[:] for row in a]
    for _ in range(50):
        off = m[0][1] ** 2 + m[0][2] ** 2 + m[1][2] ** 2
        if off < 1e-40 * (m[0][0] ** 2 + m[1][1] ** 2 + m[2][2] ** 2):
            break
        for p, q in ((0, 1), (0, 2), (1, 2)):
            if m[p][q] == 0.0:
                continue
            theta = (m[q][q] - m[p][p]) / (2 * m[p][q])
            t = math.copysign(1.0, theta) / (abs(theta) + math.sqrt(theta * theta + 1))
            c = 1 / math.sqrt(t * t + 1)
            s = t * c
            for k in range(3):
                mkp, mkq = m[k][p], m[k][q]
                m[k][p], m[k][q] = c * mkp - s * mkq, s * mkp + c * mkq
            for k in range(3):
                mpk, mqk = m[p][k], m[q][k]
                m[p][k], m[q][k] = c * mpk - s * mqk, s * mpk + c * mqk
    return sorted([m[0][0], m[1][1], m[2][2]])


def check_inertia(name, inertia):
    for i in range(3):
        for j in range(3):
            assert inertia[i][j] == inertia[j][i], '%s: inertia not symmetric' % name
    a = inertia
    m1 = a[0][0]
    m2 = a[0][0] * a[1][1] - a[0][1] * a[1][0]
    m3 = (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
          - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
          + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
    assert m1 > 0 and m2 > 0 and m3 > 0, '%s: inertia not positive definite' % name
    e = sym_eigenvalues(inertia)
    assert e[0] > 0, '%s: inertia not positive definite' % name
    assert e[2] <= e[0] + e[1], '%s: principal moments violate the triangle inequality' % name
    return e


# ----------------------------------------------------------------------------------------------
# The links
# ----------------------------------------------------------------------------------------------

def link_parts():
    """{link: [(part name, density group, triangles)]}, geometry in the link frame (metres)."""
    el = -L1
    parts = {}
    # Base: mounting plate, pedestal column, yoke bridge and two D-shaped yoke cheeks whose round
    # ends are concentric with the shoulder pitch axis (y). Fixed; one density (aluminium).
    parts['base_link'] = [
        ('mounting_plate', 'al', box(-0.12, 0.12, -0.12, 0.12, 0.20, 0.22)),
        ('pedestal', 'al', cylinder(0.035, 'z', 0.09, 0.20)),
        ('yoke_bridge', 'al', box(-0.04, 0.04, -0.09, 0.09, 0.07, 0.09)),
        ('yoke_cheek_left', 'al', prism(d_profile(0.04, 0.04, 0.07, -1), 'y', 0.065, 0.09)),
        ('yoke_cheek_right', 'al', prism(d_profile(0.04, 0.04, 0.07, -1), 'y', -0.09, -0.065)),
    ]
    # Shoulder housing: the pitch drum (axis y) with two short collars on the yaw axis (z),
    # symmetric about the shoulder point, so its COM is exactly there.
    parts['shoulder_housing'] = [
        ('pitch_drum', 'housing', cylinder(0.038, 'y', -0.06, 0.06)),
        ('yaw_collar_top', 'housing', cylinder(0.02, 'z', 0.038, 0.05)),
        ('yaw_collar_bottom', 'housing', cylinder(0.02, 'z', -0.05, -0.038)),
    ]
    # Upper arm: the yaw motor (a drum on the long axis, just below the shoulder), the tube, and
    # the elbow motor housing (a D-shaped block along the elbow pitch axis y, its round end
    # concentric with that axis, the tube standing on its flat top).
    parts['upper_arm'] = [
        ('yaw_motor', 'motor', cylinder(0.055, 'z', -0.10, -0.05)),
        ('tube', 'structure', tube(0.016, 0.02, 'z', el + 0.035, -0.10)),
        ('elbow_housing', 'structure',
         prism(d_profile(0.035, 0.035, 0.035, -1), 'y', -0.03, 0.03, (0.0, 0.0, el))),
    ]
    # Forearm (frame at the elbow): a fork of two D-shaped cheeks around the elbow housing and a
    # bridge (the hub), the tube, and the hand: a wrist block with two gripper fingers around the
    # tool point (0, 0, -L2).
    parts['forearm'] = [
        ('fork_cheek_left', 'hub', prism(d_profile(0.04, 0.04, -0.06, +1), 'y', 0.038, 0.048)),
        ('fork_cheek_right', 'hub', prism(d_profile(0.04, 0.04, -0.06, +1), 'y', -0.048, -0.038)),
        ('fork_bridge', 'hub', box(-0.04, 0.04, -0.048, 0.048, -0.075, -0.06)),
        ('tube', 'distal', tube(0.014, 0.018, 'z', -0.42, -0.075)),
        ('wrist_block', 'distal', box(-0.025, 0.025, -0.03, 0.03, -0.445, -0.42)),
        ('finger_left', 'distal', box(-0.01, 0.01, 0.014, 0.022, -0.50, -0.445)),
        ('finger_right', 'distal', box(-0.01, 0.01, -0.022, -0.014, -0.50, -0.445)),
    ]
    return parts


def solve_two_densities(groups, mass, zc):
    """rho_a V_a + rho_b V_b = mass;  rho_a Z_a + rho_b Z_b = mass zc  (V: volume, Z: first
    moment in z of each density group)."""
    (ga, (va, za)), (gb, (vb, zb)) = groups
    det = va * zb - vb * za
    ra = (mass * zb - vb * mass * zc) / det
    rb = (va * mass * zc - mass * za) / det
    return {ga: ra, gb: rb}


def compute():
    parts = link_parts()
    targets = {  # link: (mass, COM) ; None = use one fixed density, COM from the mesh
        'base_link': None,
        'shoulder_housing': (M_SHOULDER, (0.0, 0.0, 0.0)),
        'upper_arm': (M_UPPER, (0.0, 0.0, -L1 / 3)),
        'forearm': (M_FORE, (0.0, 0.0, -L2 / 3)),
    }
    result = {}
    for link, plist in parts.items():
        rows = []
        for name, group, tris in plist:
            check_closed(link + '/' + name, tris)
            mom = moments(tris)
            assert mom[0] > 0, 'part %s/%s: negative volume (inward normals)' % (link, name)
            rows.append({'name': name, 'group': group, 'tris': tris, 'mom': mom})
        vol = {}
        for r in rows:
            v, z = vol.get(r['group'], (0.0, 0.0))
            vol[r['group']] = (v + r['mom'][0], z + r['mom'][3])
        target = targets[link]
        if target is None:
            rho = {g: RHO_BASE for g in vol}
        elif len(vol) == 1:
            (g, (v, _)), = vol.items()
            rho = {g: target[0] / v}
        else:
            assert len(vol) == 2
            rho = solve_two_densities(sorted(vol.items()), target[0], target[1][2])
        for g, d in rho.items():
            assert d > 0, '%s: density of group %s is not positive (%r)' % (link, g, d)
        tot = [0.0] * 10
        for r in rows:
            r['rho'] = rho[r['group']]
            for i in range(10):
                tot[i] += r['rho'] * r['mom'][i]
        mass = tot[0]
        com_mesh = (tot[1] / mass, tot[2] / mass, tot[3] / mass)
        if target is None:
            assert abs(com_mesh[0]) < 1e-12 and abs(com_mesh[1]) < 1e-12
            com = (0.0, 0.0, com_mesh[2])
        else:
            com = target[1]
            assert abs(mass - target[0]) < 1e-12, '%s: mass %r' % (link, mass)
            for i in range(3):
                assert abs(com_mesh[i] - com[i]) < 1e-12, '%s: COM %r' % (link, com_mesh)
            mass = target[0]
        # inertia about the link origin, then about the declared COM (parallel-axis theorem)
        sxx, syy, szz, sxy, syz, szx = tot[4], tot[5], tot[6], tot[7], tot[8], tot[9]
        cx, cy, cz = com
        ixx = (syy + szz) - mass * (cy * cy + cz * cz)
        iyy = (sxx + szz) - mass * (cx * cx + cz * cz)
        izz = (sxx + syy) - mass * (cx * cx + cy * cy)
        ixy = -(sxy - mass * cx * cy)
        iyz = -(syz - mass * cy * cz)
        ixz = -(szx - mass * cz * cx)
        raw = {'ixx': ixx, 'iyy': iyy, 'izz': izz, 'ixy': ixy, 'ixz': ixz, 'iyz': iyz}
        scale = max(ixx, iyy, izz)
        inertia = dict(raw)
        for k in ('ixy', 'ixz', 'iyz'):
            assert abs(raw[k]) < 1e-15 * scale, '%s: product of inertia %s = %r' % (link, k, raw[k])
            inertia[k] = 0.0
        tensor = [[inertia['ixx'], inertia['ixy'], inertia['ixz']],
                  [inertia['ixy'], inertia['iyy'], inertia['iyz']],
                  [inertia['ixz'], inertia['iyz'], inertia['izz']]]
        principal = check_inertia(link, tensor)
        result[link] = {'rows': rows, 'rho': rho, 'mass': mass, 'com': com, 'com_mesh': com_mesh,
                        'inertia': inertia, 'raw': raw, 'principal': principal}
    return result


# ----------------------------------------------------------------------------------------------
# Output
# ----------------------------------------------------------------------------------------------

def fmt(x):
    return repr(float(x))


def write_stl(path, link, tris):
    header = ('PERA %s, binary STL, metres, link frame; tools/make_pera_assets.py' % link)
    header = header.encode('ascii')[:80].ljust(80, b' ')
    out = [header, struct.pack('<I', len(tris))]
    for a, b, c in tris:
        ux, uy, uz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
        vx, vy, vz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
        nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
        n = math.sqrt(nx * nx + ny * ny + nz * nz)
        out.append(struct.pack('<12fH', nx / n, ny / n, nz / n, *a, *b, *c, 0))
    data = b''.join(out)
    with open(path, 'wb') as f:
        f.write(data)
    return len(data)


def part_table(res, link):
    lines = ['%-18s %-9s %5s %14s %10s %9s %22s' %
             ('part', 'group', 'tris', 'volume [m^3]', 'rho', 'mass [kg]', 'mesh COM z [m]')]
    for r in res[link]['rows']:
        v = r['mom'][0]
        lines.append('%-18s %-9s %5d %14.6e %10.2f %9.5f %22.15f' % (
            r['name'], r['group'], len(r['tris']), v, r['rho'], r['rho'] * v, r['mom'][3] / v))
    return lines


def link_summary(res, link):
    d = res[link]
    i = d['inertia']
    return ('%-16s mass %s kg, COM (%s, %s, %s) m\n'
            '%-16s ixx %s iyy %s izz %s ixy %s ixz %s iyz %s kg m^2' % (
                link, fmt(d['mass']), fmt(d['com'][0]), fmt(d['com'][1]), fmt(d['com'][2]),
                '', fmt(i['ixx']), fmt(i['iyy']), fmt(i['izz']), fmt(i['ixy']), fmt(i['ixz']),
                fmt(i['iyz'])))


LINKS = ('base_link', 'shoulder_housing', 'upper_arm', 'forearm')


def report(res):
    lines = []
    for link in LINKS:
        lines.append('== %s' % link)
        lines += part_table(res, link)
        d = res[link]
        lines.append('densities: ' + ', '.join('%s %s kg/m^3' % (g, fmt(v))
                                               for g, v in sorted(d['rho'].items())))
        lines.append(link_summary(res, link))
        raw = d['raw']
        lines.append('%-16s raw products of inertia: ixy %.3e ixz %.3e iyz %.3e; mesh COM '
                     'residual (%.3e, %.3e, %.3e)' % (
                         '', raw['ixy'], raw['ixz'], raw['iyz'],
                         d['com_mesh'][0] - d['com'][0], d['com_mesh'][1] - d['com'][1],
                         d['com_mesh'][2] - d['com'][2]))
        lines.append('%-16s principal moments %s' % ('', ', '.join('%.6e' % e for e in d['principal'])))
        lines.append('')
    return lines


def inertial_xml(d):
    i = d['inertia']
    return ('    <inertial>\n'
            '      <origin xyz="%s %s %s" rpy="0 0 0"/>\n'
            '      <mass value="%s"/>\n'
            '      <inertia ixx="%s" ixy="%s" ixz="%s" iyy="%s" iyz="%s" izz="%s"/>\n'
            '    </inertial>\n' % (
                fmt(d['com'][0]), fmt(d['com'][1]), fmt(d['com'][2]), fmt(d['mass']),
                fmt(i['ixx']), fmt(i['ixy']), fmt(i['ixz']), fmt(i['iyy']), fmt(i['iyz']),
                fmt(i['izz'])))


def link_xml(link, d, rgba, material):
    mesh = 'meshes/%s.stl' % link
    geom = ('      <origin xyz="0 0 0" rpy="0 0 0"/>\n'
            '      <geometry>\n        <mesh filename="%s"/>\n      </geometry>\n' % mesh)
    return ('  <link name="%s">\n%s'
            '    <visual>\n%s      <material name="%s">\n        <color rgba="%s"/>\n'
            '      </material>\n    </visual>\n'
            '    <collision>\n%s    </collision>\n'
            '  </link>\n' % (link, inertial_xml(d), geom, material, rgba, geom))


def joint_xml(name, parent, child, xyz, axis, k):
    lo, hi = LIMITS[k]
    return ('  <joint name="%s" type="revolute">\n'
            '    <parent link="%s"/>\n    <child link="%s"/>\n'
            '    <origin xyz="%s" rpy="0 0 0"/>\n'
            '    <axis xyz="%s"/>\n'
            '    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>\n'
            '    <dynamics damping="0" friction="0"/>\n'
            '  </joint>\n' % (name, parent, child, xyz, axis, fmt(lo), fmt(hi), fmt(EFFORT[k]),
                              fmt(VELOCITY)))


def urdf_text(res, table):
    comment = [
        'PERA (Philips Experimental Robot Arm), 3 joints: shoulder pitch, shoulder yaw, elbow.',
        'GENERATED by tools/make_pera_assets.py - do not edit; rerun the tool instead.',
        '',
        'z up; the arm hangs along -z at q = 0. R1 = Ry(q1), R2 = R1 Rz(q2), R3 = R2 Ry(q3);',
        'elbow = R2 (0,0,-L1), tip (tool0) = elbow + R3 (0,0,-L2); L1 = 0.32 m, L2 = 0.48 m.',
        'Masses (paper, Table 1): upper_arm 2.9 kg with COM at L1/3 below the shoulder, forearm',
        'with hand 1.0 kg with COM at L2/3 below the elbow, both exactly on the link axis; the',
        'shoulder_housing (0.2 kg, extra) has its COM at the shoulder point, so the gravity',
        'potential is exactly the paper\'s V(q). tool0 is a massless frame.',
        '',
        'Inertias: each link is a union of closed solid part meshes (meshes/<link>.stl) of uniform',
        'density. Volumes, COMs and inertia tensors of the parts are computed from their',
        'triangles (float32 vertices, as stored) by the divergence theorem (Eberly, "Polyhedral',
        'Mass Properties", after Mirtich 1996). Two densities per moving link are solved from the',
        'mesh volumes and first moments so that mass and COM are exact; inertias are summed about',
        'the declared COM (parallel-axis theorem), full tensor in link axes. Products of inertia',
        'vanish by symmetry (residuals < 1e-15 relative are written as 0).',
        'Densities are effective values (motors and housings are modelled as solids).',
        '',
    ] + table
    assert not any('--' in line for line in comment), 'XML comments must not contain --'
    head = ('<?xml version="1.0"?>\n<!--\n' + ''.join(
        ('  ' + line).rstrip() + '\n' for line in comment) + '-->\n')
    s = [head, '<robot name="pera">\n']
    s.append(link_xml('base_link', res['base_link'], '0.35 0.36 0.38 1', 'base_grey'))
    s.append(joint_xml('shoulder_pitch', 'base_link', 'shoulder_housing', '0 0 0', '0 1 0', 0))
    s.append(link_xml('shoulder_housing', res['shoulder_housing'], '0.15 0.15 0.17 1',
                      'motor_black'))
    s.append(joint_xml('shoulder_yaw', 'shoulder_housing', 'upper_arm', '0 0 0', '0 0 1', 1))
    s.append(link_xml('upper_arm', res['upper_arm'], '0.85 0.55 0.15 1', 'pera_orange'))
    s.append(joint_xml('elbow_pitch', 'upper_arm', 'forearm', '0 0 %s' % fmt(-L1), '0 1 0', 2))
    s.append(link_xml('forearm', res['forearm'], '0.80 0.80 0.82 1', 'pera_silver'))
    s.append('  <joint name="tool0_joint" type="fixed">\n'
             '    <parent link="forearm"/>\n    <child link="tool0"/>\n'
             '    <origin xyz="0 0 %s" rpy="0 0 0"/>\n'
             '  </joint>\n' % fmt(-L2))
    s.append('  <link name="tool0"/>\n')
    s.append('</robot>\n')
    return ''.join(s)


def readme_text(res, sizes):
    lines = [
        '# PERA robot description',
        '',
        'Generated by `tools/make_pera_assets.py` (Python 3 standard library only); do not edit',
        'these files by hand. Regenerate (byte-identical output) with:',
        '',
        '    python3 tools/make_pera_assets.py',
        '',
        '- `pera.urdf`: the 3-joint PERA arm (shoulder_pitch about y, shoulder_yaw about the upper',
        '  arm\'s long axis z, elbow_pitch about y), z up, hanging along -z at q = 0; L1 = 0.32 m,',
        '  L2 = 0.48 m; effort limits 18.77, 3.32, 7.72 N m; end-effector frame `tool0`.',
        '- `meshes/<link>.stl`: binary STL, metres, vertices in the link frame; used as visual',
        '  and collision geometry (paths relative to the URDF).',
        '',
        'Inertial values are computed from the part meshes (divergence theorem), with per-part',
        'densities solved so that the masses and COMs match the paper exactly (see the tool\'s',
        'docstring). Joint friction and damping are 0 in the file: friction is the plant\'s job.',
        '',
        '| link | mass [kg] | COM [m] | ixx | iyy | izz [kg m^2] | triangles | STL bytes |',
        '|---|---|---|---|---|---|---|---|',
    ]
    for link in LINKS:
        d = res[link]
        i = d['inertia']
        ntri = sum(len(r['tris']) for r in d['rows'])
        lines.append('| %s | %s | (0, 0, %.6f) | %.6e | %.6e | %.6e | %d | %d |' % (
            link, fmt(d['mass']), d['com'][2], i['ixx'], i['iyy'], i['izz'], ntri, sizes[link]))
    lines += ['', 'Products of inertia are 0 (symmetric parts). `tool0` is massless.', '',
              'Parts and densities (printed by the tool):', '', '```']
    lines += report(res)
    while lines[-1] == '':
        lines.pop()
    lines += ['```', '']
    return '\n'.join(lines)


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = argv[1] if len(argv) > 1 else os.path.join(here, '..', 'assets', 'pera')
    out_dir = os.path.normpath(out_dir)
    os.makedirs(os.path.join(out_dir, 'meshes'), exist_ok=True)
    res = compute()
    table = report(res)
    sizes = {}
    for link in LINKS:
        tris = [t for r in res[link]['rows'] for t in r['tris']]
        sizes[link] = write_stl(os.path.join(out_dir, 'meshes', link + '.stl'), link, tris)
    compact = []
    for link in LINKS:
        compact += part_table(res, link)
        compact.append('densities: ' + ', '.join('%s %.6g kg/m^3' % (g, v)
                                                 for g, v in sorted(res[link]['rho'].items())))
        compact.append('')
    with open(os.path.join(out_dir, 'pera.urdf'), 'w', encoding='ascii', newline='\n') as f:
        f.write(urdf_text(res, compact[:-1]))
    with open(os.path.join(out_dir, 'README.md'), 'w', encoding='ascii', newline='\n') as f:
        f.write(readme_text(res, sizes))
    print('\n'.join(table))
    print('wrote %s (pera.urdf, README.md, meshes/*.stl: %d bytes)' % (out_dir, sum(sizes.values())))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
