#!/usr/bin/python3
"""Generator of the built-in catalog vehicle `saturn-c5-like`.

Writes api/catalog/vehicles/saturn-c5-like.json: the Saturn C-5 without fins of
NASA CR-326 (Blackburn & St. John, 1965) as eight frozen-coefficient flight-time
bands (30, 40, ..., 100 s, each valid +/- 5 s).

Everything is computed here from the figures listed in the tables below; the
model and every source are described in docs/catalog/saturn-c5-like.md.  Each
bending mode also carries its bending-moment distribution M_i = EI Y_i'' (force
method from the inertia loads, per metre of gimbal deflection), and the vehicle
names the stations where loads are read (section 8b; docs section 13).
CR-326's timing (M = 1.345 at 70 s), its Table II altitudes, Table I step
schedule and its control structure win over the AS-506 public data sheet
(shared/data/saturn-v-public-data.md), which supplies mass, thrust, pitch
programme and stage layout.  Figures marked [EST] are estimates made here.

Usage:  /usr/bin/python3 scripts/catalog/build_saturn_c5_like.py [--out FILE] [--quiet]
Needs numpy (Debian: apt-get install python3-numpy).  The output is
deterministic: the same inputs give the same bytes.
"""

import argparse
import json
import math
import os
import re
import sys

import numpy as np

# ----------------------------------------------------------------------------
# 0. Constants
# ----------------------------------------------------------------------------
G0 = 9.80665            # m/s^2, standard gravity (US-1976; CR-326's g_g)
R_STAR = 8.31432        # J/(mol K), US-1976 universal gas constant
M0_AIR = 0.0289644      # kg/mol, US-1976 sea-level molar mass
GAMMA = 1.4
R0_EARTH = 6356766.0    # m, US-1976 effective Earth radius for geopotential

FLIGHT_TIMES = [30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0]

# ----------------------------------------------------------------------------
# 1. Body of revolution (lead's fixed decision 1; x from nose tip, positive aft)
#    Derived so that at 70 s (M = 1.345, U = 401.699 m/s) the four conic regions
#    meet a gust front at tau = 0, 0.0216, 0.0500, 0.0930 s, pure penetration ends
#    at 0.1065 s and total immersion takes 0.2629 s (CR-326 Sec. III.B).
# ----------------------------------------------------------------------------
BODY_STATIONS = [0.0, 1.1, 8.6767, 11.5767, 20.0850, 28.5850, 37.3580, 42.7810, 105.6067]
BODY_RADII = [0.0, 0.317, 0.317, 1.956, 1.956, 3.302, 3.302, 5.029, 5.029]
BODY_LENGTH = BODY_STATIONS[-1]
GIMBAL_STATION = 105.0              # m (lead's decision; data sheet [CP]: 105.16 from the tip)
# m [EST]: the attitude/rate reference sits near the forward node of the first mode's slope
# (S-II forward skirt, 43.7-48 m [CP]) so the control loop is gain-stabilized against bending.
# At the instrument unit (25.3 m, where the flown vehicle's platform was) the loop of this
# model drives modes 1 and 2 unstable with any of the filters tried; see
# docs/catalog/saturn-c5-like.md §9 for the sweep that chose 50 m.
ATTITUDE_SENSOR_STATION = 50.0
FLOW_SENSOR_STATION = 0.5           # m, Q-ball on the escape-tower nose

# ----------------------------------------------------------------------------
# 2. U.S. Standard Atmosphere 1976 (0-86 km geometric, first seven layers)
# ----------------------------------------------------------------------------
_US76_LAYERS = [  # base geopotential height (m'), lapse rate (K/m')
    (0.0, -0.0065), (11000.0, 0.0), (20000.0, 0.001), (32000.0, 0.0028),
    (47000.0, 0.0), (51000.0, -0.0028), (71000.0, -0.002), (84852.0, None)]


def _us76_bases():
    bases = []
    t_b, p_b = 288.15, 101325.0
    for i, (h_b, lapse) in enumerate(_US76_LAYERS[:-1]):
        bases.append((h_b, lapse, t_b, p_b))
        h_top = _US76_LAYERS[i + 1][0]
        t_top = t_b + lapse * (h_top - h_b)
        if lapse == 0.0:
            p_top = p_b * math.exp(-G0 * M0_AIR * (h_top - h_b) / (R_STAR * t_b))
        else:
            p_top = p_b * (t_b / t_top) ** (G0 * M0_AIR / (R_STAR * lapse))
        t_b, p_b = t_top, p_top
    return bases


_US76_BASES = _us76_bases()


def us76(z_m):
    """Geometric altitude z (m) -> (T K, p Pa, rho kg/m^3, a m/s), US-1976."""
    if not (-5000.0 <= z_m <= 86000.0):
        raise ValueError("altitude outside the US-1976 lower atmosphere: %r" % z_m)
    h = R0_EARTH * z_m / (R0_EARTH + z_m)          # geopotential height, m'
    layer = _US76_BASES[0]
    for base in _US76_BASES:
        if h >= base[0]:
            layer = base
    h_b, lapse, t_b, p_b = layer
    t = t_b + lapse * (h - h_b)
    if lapse == 0.0:
        p = p_b * math.exp(-G0 * M0_AIR * (h - h_b) / (R_STAR * t_b))
    else:
        p = p_b * (t_b / t) ** (G0 * M0_AIR / (R_STAR * lapse))
    rho = p * M0_AIR / (R_STAR * t)
    a = math.sqrt(GAMMA * R_STAR * t / M0_AIR)
    return t, p, rho, a


P_SEA_LEVEL = 101325.0

# ----------------------------------------------------------------------------
# 3. Trajectory
# ----------------------------------------------------------------------------
# CR-326 Table II: altitude at flight time (band interval ends).  The OCR reads
# the 50-s band as "55 to 60 s"; it is 45 to 60 s (15-s windows), so 3594 m
# belongs to 45 s.
TABLE_II_T = np.array([45.0, 55.0, 60.0, 65.0, 70.0, 75.0, 80.0, 85.0, 90.0, 92.5])
TABLE_II_H = np.array([3594.0, 5787.0, 7104.0, 8573.0, 10200.0, 11987.0, 13940.0,
                       16063.0, 18361.0, 19525.0])
T_REF = 70.0            # polynomial centre, s
TRAJ_DEGREE = 3         # least-squares cubic: linear vertical acceleration

# Data sheet Sec. 3 [OL]: pitch above local horizon (FER Fig. 11-1 digitised).
PITCH_T = np.array([0.0, 13.2, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0, 100.0])
PITCH_DEG = np.array([90.0, 90.0, 85.9, 81.4, 75.2, 69.0, 60.6, 53.5, 47.3, 41.8])

MACH_70 = 1.345         # CR-326 Sec. III.B: the 70-s growth functions are at M = 1.345


class ClampedSpline:
    """Cubic spline through (x, y) with given end slopes; constant outside."""

    def __init__(self, x, y, slope0=0.0, slope1=0.0):
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        n = len(x)
        hs = np.diff(x)
        a_mat = np.zeros((n, n))
        rhs = np.zeros(n)
        # unknowns: second derivatives M_i
        a_mat[0, 0], a_mat[0, 1] = hs[0] / 3.0, hs[0] / 6.0
        rhs[0] = (y[1] - y[0]) / hs[0] - slope0
        a_mat[-1, -2], a_mat[-1, -1] = hs[-1] / 6.0, hs[-1] / 3.0
        rhs[-1] = slope1 - (y[-1] - y[-2]) / hs[-1]
        for i in range(1, n - 1):
            a_mat[i, i - 1] = hs[i - 1] / 6.0
            a_mat[i, i] = (hs[i - 1] + hs[i]) / 3.0
            a_mat[i, i + 1] = hs[i] / 6.0
            rhs[i] = (y[i + 1] - y[i]) / hs[i] - (y[i] - y[i - 1]) / hs[i - 1]
        self.m = np.linalg.solve(a_mat, rhs)   # tridiagonal, small
        self.x, self.y, self.h = x, y, hs

    def __call__(self, t):
        x, y, m, hs = self.x, self.y, self.m, self.h
        if t <= x[0]:
            return float(y[0])
        if t >= x[-1]:
            return float(y[-1])
        i = int(np.searchsorted(x, t) - 1)
        i = min(max(i, 0), len(hs) - 1)
        h = hs[i]
        a = (x[i + 1] - t) / h
        b = (t - x[i]) / h
        return float(a * y[i] + b * y[i + 1]
                     + ((a ** 3 - a) * m[i] + (b ** 3 - b) * m[i + 1]) * h * h / 6.0)


def pchip(xs, ys, t):
    """Monotone piecewise-cubic Hermite interpolation (Fritsch-Carlson)."""
    xs = np.asarray(xs, float)
    ys = np.asarray(ys, float)
    n = len(xs)
    h = np.diff(xs)
    d = np.diff(ys) / h
    m = np.zeros(n)
    m[0], m[-1] = d[0], d[-1]
    for i in range(1, n - 1):
        if d[i - 1] * d[i] <= 0.0:
            m[i] = 0.0
        else:
            w1 = 2.0 * h[i] + h[i - 1]
            w2 = h[i] + 2.0 * h[i - 1]
            m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i])
    if t <= xs[0]:
        return float(ys[0])
    if t >= xs[-1]:
        return float(ys[-1])
    i = int(np.searchsorted(xs, t) - 1)
    s = (t - xs[i]) / h[i]
    h00 = 2 * s ** 3 - 3 * s ** 2 + 1
    h10 = s ** 3 - 2 * s ** 2 + s
    h01 = -2 * s ** 3 + 3 * s ** 2
    h11 = s ** 3 - s ** 2
    return float(h00 * ys[i] + h10 * h[i] * m[i] + h01 * ys[i + 1] + h11 * h[i] * m[i + 1])


class Trajectory:
    """h(t) = smooth least-squares cubic + clamped spline of its residuals.

    The cubic carries the physics (vertical acceleration linear in t) and is used
    for extrapolation and for dh/dt; the residual spline (zero end slopes,
    constant outside 45-92.5 s) makes h(t) pass through every Table II point.
    """

    def __init__(self):
        self.coef = np.polyfit(TABLE_II_T - T_REF, TABLE_II_H, TRAJ_DEGREE)
        self.dcoef = np.polyder(self.coef)
        self.ddcoef = np.polyder(self.dcoef)
        resid = TABLE_II_H - np.polyval(self.coef, TABLE_II_T - T_REF)
        self.residuals = resid
        self.resid_spline = ClampedSpline(TABLE_II_T, resid)
        # velocity scale k: U = k hdot / sin(theta), M(70 s) = 1.345 exactly
        _, _, _, a70 = us76(self.altitude(T_REF))
        u70 = MACH_70 * a70
        self.k = u70 * math.sin(math.radians(self.pitch_deg(T_REF))) / self.climb_rate(T_REF)

    def altitude(self, t):
        return float(np.polyval(self.coef, t - T_REF)) + self.resid_spline(t)

    def climb_rate(self, t):
        return float(np.polyval(self.dcoef, t - T_REF))

    def vertical_acceleration(self, t):
        return float(np.polyval(self.ddcoef, t - T_REF))

    @staticmethod
    def pitch_deg(t):
        return pchip(PITCH_T, PITCH_DEG, t)

    def velocity(self, t):
        return self.k * self.climb_rate(t) / math.sin(math.radians(self.pitch_deg(t)))

    def mach(self, t):
        return self.velocity(t) / us76(self.altitude(t))[3]


# ----------------------------------------------------------------------------
# 4. Mass properties, thrust, drag
# ----------------------------------------------------------------------------
# Data sheet Sec. 2 "Mass properties [EST]" (AS-506 estimates: CG +/-5 %, I +/-15 %).
MP_T = np.array([0.0, 30.0, 60.0, 80.0, 100.0])
MP_MASS = np.array([2899.0e3, 2506.0e3, 2107.0e3, 1840.0e3, 1573.0e3])     # kg
MP_CG = np.array([77.2, 77.0, 76.3, 75.3, 73.7])                          # m from tip
MP_I = np.array([9.1e8, 8.8e8, 8.4e8, 8.1e8, 7.6e8])                       # kg m^2


def table_mass(t):
    return float(np.interp(t, MP_T, MP_MASS))


def table_cg(t):
    return float(np.interp(t, MP_T, MP_CG))


def table_inertia(t):
    return float(np.interp(t, MP_T, MP_I))


# Thrust: five F-1s, F = 5 [F_SL + (F_vac - F_SL)(1 - p/p0)].
F_SL_ENGINE = 34.35e6 / 5.0     # N, 34.35 MN at liftoff [FER via OL]
F_VAC_ENGINE = 7.9146e6         # N, vacuum per engine [EST; OL derives 7,914.6 kN]
N_ENGINES = 5
SWIVEL_FRACTION = 0.8           # four outboard of five gimballed [HR]; CR-326 "four-fifths"


def thrust(p_pa):
    return N_ENGINES * (F_SL_ENGINE + (F_VAC_ENGINE - F_SL_ENGINE) * (1.0 - p_pa / P_SEA_LEVEL))


S_REF = 79.46                   # m^2, base area pi 5.029^2 (data sheet Sec. 7)
# Axial-force coefficient C_A(M) [EST]: power-on, incl. base drag, representative of
# the 0.30-0.55 range the data sheet's reconstruction assumed (transonic peak).
CA_MACH = [0.0, 0.6, 1.1, 1.3, 2.2, 3.0]
CA_VALUE = [0.30, 0.30, 0.55, 0.55, 0.42, 0.38]


def axial_force_coefficient(mach):
    return float(np.interp(mach, CA_MACH, CA_VALUE))


# ----------------------------------------------------------------------------
# 5. Stage layout and propellant (x from the tip, data-sheet stations [CP])
# ----------------------------------------------------------------------------
def sta(sta_in):
    """Saturn V vehicle station (inches) -> x from the tip (m), tip at STA 4240 [EST]."""
    return (4240.0 - sta_in) * 0.0254


X_SIC_FWD_SKIRT_TOP = sta(1541.0)     # 68.55
X_SIC_LOX_CYL_TOP = sta(1401.0)       # 72.11
X_SIC_LOX_CYL_BOT = sta(912.0)        # 84.53
X_SIC_RP1_CYL_TOP = sta(602.0)        # 92.41
X_SIC_RP1_CYL_BOT = sta(365.0)        # 98.43
X_SIC_THRUST_AFT = sta(112.0)         # 104.85
DOME_HEIGHT = 140.0 * 0.0254          # 3.556 m ellipsoidal domes [CP]; RP-1 assumed same [EST]
R_SIC = 5.029                         # m [CP]
A_SIC = math.pi * R_SIC ** 2
# Equal-volume flat bottom: an ellipsoidal dome of height d holds (2/3) pi R^2 d,
# the volume of a cylinder (2/3) d long, so the equivalent flat bottom lies (2/3) d
# aft of the cylinder's aft end.
X_LOX_BOTTOM = X_SIC_LOX_CYL_BOT + 2.0 / 3.0 * DOME_HEIGHT      # 86.90 m
X_RP1_BOTTOM = X_SIC_RP1_CYL_BOT + 2.0 / 3.0 * DOME_HEIGHT      # 100.80 m

RHO_LOX = 1141.0   # kg/m^3 (data sheet)
RHO_RP1 = 805.0    # kg/m^3 (data sheet)
RHO_LH2 = 70.85    # kg/m^3 [EST, saturated LH2 near 20 K]
OF_SIC = 2.325     # S-IC burn mixture ratio (data sheet)
LOX_0 = 1468594.0  # kg at hold-down release [FER via OL]
RP1_0 = 637830.0   # kg

# S-II / S-IVB propellant split [EST: O/F 5.0]; not sloshing (CR-326 slosh only the booster).
SII_TOTAL, SII_DRY = 479964.0, 36158.0
SIVB_TOTAL, SIVB_DRY = 119119.0, 11273.0
OF_UPPER = 5.0
SII_LOX = (SII_TOTAL - SII_DRY) * OF_UPPER / (1.0 + OF_UPPER)
SII_LH2 = (SII_TOTAL - SII_DRY) / (1.0 + OF_UPPER)
SIVB_LOX = (SIVB_TOTAL - SIVB_DRY) * OF_UPPER / (1.0 + OF_UPPER)
SIVB_LH2 = (SIVB_TOTAL - SIVB_DRY) / (1.0 + OF_UPPER)
A_SIVB = math.pi * 3.302 ** 2

F1_DRY = 8391.0    # kg per F-1 [EST, public F-1 dry mass]; lumped at the body's aft end


def _column(mass, x_bottom, rho, area):
    """Flat-bottom liquid column: (x_top, x_bottom) for mass at density rho."""
    return (x_bottom - mass / (rho * area), x_bottom)


_SII_LOX_COL = _column(SII_LOX, 62.30, RHO_LOX, A_SIC)
_SII_LH2_COL = _column(SII_LH2, _SII_LOX_COL[0], RHO_LH2, A_SIC)
_SIVB_LOX_COL = _column(SIVB_LOX, 37.30, RHO_LOX, A_SIVB)
_SIVB_LH2_COL = _column(SIVB_LH2, _SIVB_LOX_COL[0], RHO_LH2, A_SIVB)

# Non-S-IC-propellant items: (name, mass kg, x0, x1, source).  x0 == x1 is a point mass.
# Masses: data sheet Sec. 2 [FER via OL]; splits inside a stage and extents [EST].
STRUCTURE_ITEMS = [
    ("LES nose, canards, Q-ball", 250.0, 0.0, 1.1, "EST split of LES 4,042 kg"),
    ("LES motors", 2950.0, 1.1, 6.6, "EST split of LES 4,042 kg; [CP] 1.1-6.6 m"),
    ("LES tower, boost cover", 842.0, 6.6, 9.0, "EST split of LES 4,042 kg"),
    ("CM", 5560.0, 9.0, 11.9, "EST split of CSM 28,806 kg; [CP] 9.0-11.9 m"),
    ("SM", 28806.0 - 5560.0, 11.9, 16.4, "CSM 28,806 kg less CM; [CP] 11.9-16.4 m"),
    ("SLA", 1792.0, 16.4, 24.9, "FER; [CP] 16.4-24.9 m"),
    ("LM ascent stage", 15095.0 / 3.0, 17.5, 20.5, "EST 1/3 of LM 15,095 kg"),
    ("LM descent stage", 15095.0 * 2.0 / 3.0, 20.5, 23.9, "EST 2/3 of LM 15,095 kg"),
    ("IU", 1939.0, sta(3258.56), sta(3222.56), "FER; [CP]"),
    ("S-IVB fwd skirt", 700.0, sta(3222.56), sta(3100.56), "EST split of S-IVB dry 11,273 kg"),
    ("S-IVB tanks", 6500.0, 27.5, 36.8, "EST split of S-IVB dry"),
    ("S-IVB aft skirt, thrust structure", 2400.0, sta(2832.0), sta(2746.5), "EST split of S-IVB dry"),
    ("S-IVB J-2", 1673.0, sta(2746.5), 40.0, "EST split of S-IVB dry"),
    ("S-IVB LH2", SIVB_LH2, _SIVB_LH2_COL[0], _SIVB_LH2_COL[1], "EST O/F 5.0 of S-IVB propellant"),
    ("S-IVB LOX", SIVB_LOX, _SIVB_LOX_COL[0], _SIVB_LOX_COL[1], "EST O/F 5.0 of S-IVB propellant"),
    ("S-II/S-IVB interstage", 3663.0, sta(2746.5), sta(2519.0), "FER; [CP] flare"),
    ("S-II fwd skirt", 3000.0, sta(2519.0), sta(2387.0), "EST split of S-II dry 36,158 kg"),
    ("S-II tanks", 17793.0, 45.0, 62.0, "EST split of S-II dry"),
    ("S-II aft skirt, thrust structure", 7000.0, sta(1848.0), sta(1760.0), "EST split of S-II dry"),
    ("S-II J-2 x5", 8365.0, sta(1760.0), 66.2, "EST split of S-II dry"),
    ("S-II LH2", SII_LH2, _SII_LH2_COL[0], _SII_LH2_COL[1], "EST O/F 5.0 of S-II propellant"),
    ("S-II LOX", SII_LOX, _SII_LOX_COL[0], _SII_LOX_COL[1], "EST O/F 5.0 of S-II propellant"),
    ("S-IC/S-II interstage", 5206.0, sta(1760.0), sta(1541.0), "FER; [CP]"),
    ("S-IC fwd skirt", 3200.0, X_SIC_FWD_SKIRT_TOP, X_SIC_LOX_CYL_TOP, "EST split of S-IC dry 130,423 kg"),
    ("S-IC LOX tank", 20000.0, X_SIC_LOX_CYL_TOP - DOME_HEIGHT, X_SIC_LOX_CYL_BOT + DOME_HEIGHT,
     "EST split of S-IC dry"),
    ("S-IC intertank", 6500.0, X_SIC_LOX_CYL_BOT, X_SIC_RP1_CYL_TOP, "EST split of S-IC dry"),
    ("S-IC RP-1 tank", 11000.0, X_SIC_RP1_CYL_TOP - DOME_HEIGHT, X_SIC_RP1_CYL_BOT + DOME_HEIGHT,
     "EST split of S-IC dry"),
    ("S-IC aft systems: fins, fairings, heat shield, engine accessories, lines", None,
     X_SIC_RP1_CYL_BOT, BODY_LENGTH, "EST remainder of S-IC dry"),
    ("S-IC thrust structure", 28000.0, X_SIC_RP1_CYL_BOT, BODY_LENGTH,
     "EST split of S-IC dry"),
    ("F-1 engines x5", N_ENGINES * F1_DRY, BODY_LENGTH, BODY_LENGTH, "EST 8,391 kg each, at the aft end"),
]
SIC_DRY = 130423.0


def _fill_sic_remainder(items):
    sic_names = [n for (n, _, _, _, _) in items if n.startswith("S-IC ") or n.startswith("F-1")]
    known = sum(m for (n, m, _, _, _) in items if n in sic_names and m is not None)
    out = []
    for (n, m, x0, x1, src) in items:
        if m is None:
            m = SIC_DRY - known
        out.append((n, m, x0, x1, src))
    return out


STRUCTURE_ITEMS = _fill_sic_remainder(STRUCTURE_ITEMS)


# ----------------------------------------------------------------------------
# 6. Slosh (data sheet Sec. 5, flat-bottom cylinder [SP106]; location: derivation
#    in the doc -- Dodge/Abramson spring-mass point, consistent with CR-326's
#    equations, which carry the slosh-mass weight moment m_S g xi)
# ----------------------------------------------------------------------------
XI1 = 1.8412    # first root of J1'
# Ring-baffled S-IC tanks [CP]: Miles' ring-baffle damping zeta = 2.83 exp(-4.6 d/R) alpha^1.5
# [SM] with a baffle at d/R = 0.3 below the surface blocking alpha = 0.25 of the tank area
# [EST] gives 0.089: light next to the rigid/control roots (zeta 0.3-0.4), as CR-326 says, and
# what lets the impulsive responses settle to about 1 % by 20 s as CR-326 reports (zeta 0.005
# would leave 77 % of a 0.42 Hz slosh oscillation after 20 s).
SLOSH_DAMPING = round(2.83 * math.exp(-4.6 * 0.3) * 0.25 ** 1.5, 4)
BENDING_DAMPING = 0.005  # data sheet Sec. 4 [?]


def slosh_tank(liquid_mass, rho, x_bottom, axial_accel):
    """First lateral slosh mode of a flat-bottom cylinder, R = 5.029 m.

    Returns dict with depth h, slosh mass m1, frequency, slosh-mass station, fixed
    mass m0 and its centroid height, all x positive aft (the liquid stands forward of
    its bottom, so a height z above the bottom is at x = x_bottom - z).
    """
    R = R_SIC
    h = liquid_mass / (rho * A_SIC)
    th = math.tanh(XI1 * h / R)
    m1 = liquid_mass * (2.0 / (XI1 * (XI1 ** 2 - 1.0))) * (R / h) * th
    omega2 = XI1 * axial_accel / R * th
    # height of the slosh mass above the flat bottom (see doc):
    #   z1 = h - (2R/xi1) tanh(xi1 h / 2R)     [pendulum-mass / spring-mass point]
    z1 = h - (2.0 * R / XI1) * math.tanh(XI1 * h / (2.0 * R))
    m0 = liquid_mass - m1
    z0 = (liquid_mass * h / 2.0 - m1 * z1) / m0      # keeps the liquid's c.g.
    return {
        "depth_m": h, "mass_kg": m1, "fraction": m1 / liquid_mass,
        "frequency_hz": math.sqrt(omega2) / (2.0 * math.pi),
        "z1_m": z1, "station_m": x_bottom - z1, "fixed_mass_kg": m0, "z0_m": z0,
        "x_bottom_m": x_bottom, "x_surface_m": x_bottom - h,
        "pendulum_length_m": R / (XI1 * th),
    }


def fixed_liquid_segments(tank):
    """Distribute the non-sloshing mass m0 over the column so that mass and first
    moment are exact: a linear line density if it stays positive, otherwise a
    uniform block centred on z0.  Returns [(x0, x1, lin_density_at_x0, at_x1)]."""
    h, m0, z0 = tank["depth_m"], tank["fixed_mass_kg"], tank["z0_m"]
    xb = tank["x_bottom_m"]
    c0 = m0 / h
    c1 = 12.0 * m0 * (z0 - h / 2.0) / h ** 3     # d(density)/dz
    lo, hi = c0 - c1 * h / 2.0, c0 + c1 * h / 2.0   # densities at z = 0 and z = h
    if lo >= 0.0 and hi >= 0.0:
        return [(xb - h, xb, hi, lo)]
    half = min(z0, h - z0)
    dens = m0 / (2.0 * half)
    return [(xb - z0 - half, xb - z0 + half, dens, dens)]


# ----------------------------------------------------------------------------
# 7. Bending stiffness EI(x) [EST]: thin-walled shells, EI = E pi R^3 t_eq
# ----------------------------------------------------------------------------
E_AL = 71.0e9     # Pa, 2014/2219 aluminium
E_STEEL = 200.0e9
STIFFNESS_FACTOR = 0.75  # knock-down for joint flexibility, shear, shell efficiency [EST]


def shell_ei(r, t_eq, e=E_AL):
    return e * math.pi * r ** 3 * t_eq


# (x0, x1, R0, R1, t_eq, E): radius linear between ends (outline of the data sheet).
EI_SEGMENTS = [
    (0.0, 1.1, None, None, 2.0e8, None),              # nose / canards: EI given directly
    (1.1, 6.6, 0.317, 0.317, 0.010, E_STEEL),         # LES motor case
    (6.6, 9.0, None, None, 3.0e8, None),              # LES tower truss: EI given directly
    (9.0, 11.9, None, None, 2.0e10, None),            # CM
    (11.9, 16.4, 1.956, 1.956, 0.008, E_AL),          # SM
    (16.4, 24.9, 1.956, 3.302, 0.0025, E_AL),         # SLA (honeycomb)
    (24.9, sta(3222.56), 3.302, 3.302, 0.003, E_AL),  # IU
    (sta(3222.56), sta(3100.56), 3.302, 3.302, 0.005, E_AL),   # S-IVB fwd skirt
    (sta(3100.56), sta(2832.0), 3.302, 3.302, 0.007, E_AL),    # S-IVB tank
    (sta(2832.0), sta(2746.5), 3.302, 3.302, 0.005, E_AL),     # S-IVB aft skirt
    (sta(2746.5), sta(2519.0), 3.302, 5.029, 0.005, E_AL),     # S-II/S-IVB interstage flare
    (sta(2519.0), sta(2387.0), 5.029, 5.029, 0.005, E_AL),     # S-II fwd skirt
    (sta(2387.0), sta(1848.0), 5.029, 5.029, 0.006, E_AL),     # S-II tanks
    (sta(1848.0), sta(1760.0), 5.029, 5.029, 0.005, E_AL),     # S-II aft skirt
    (sta(1760.0), sta(1541.0), 5.029, 5.029, 0.006, E_AL),     # S-IC/S-II interstage
    (sta(1541.0), sta(1401.0), 5.029, 5.029, 0.007, E_AL),     # S-IC fwd skirt
    (sta(1401.0), sta(912.0), 5.029, 5.029, 0.014, E_AL),      # S-IC LOX tank
    (sta(912.0), sta(602.0), 5.029, 5.029, 0.008, E_AL),       # S-IC intertank
    (sta(602.0), sta(365.0), 5.029, 5.029, 0.012, E_AL),       # S-IC RP-1 tank
    (sta(365.0), BODY_LENGTH, 5.029, 5.029, 0.020, E_AL),      # S-IC thrust structure
]


def ei_pieces():
    """Piecewise-constant EI: frustums split in 8 pieces (R^3 at piece midpoints)."""
    out = []
    for (x0, x1, r0, r1, t, e) in EI_SEGMENTS:
        if r0 is None:
            out.append((x0, x1, t * STIFFNESS_FACTOR))
            continue
        n = 1 if r0 == r1 else 8
        for k in range(n):
            a = x0 + (x1 - x0) * k / n
            b = x0 + (x1 - x0) * (k + 1) / n
            r = r0 + (r1 - r0) * (k + 0.5) / n
            out.append((a, b, shell_ei(r, t, e) * STIFFNESS_FACTOR))
    return out


# ----------------------------------------------------------------------------
# 8. Finite-element free-free beam (Hermite cubic elements)
# ----------------------------------------------------------------------------
GAUSS_X, GAUSS_W = np.polynomial.legendre.leggauss(5)


def hermite(s, le):
    """Shape functions and their 2nd x-derivatives at local s in [0, 1]."""
    n = np.array([1 - 3 * s ** 2 + 2 * s ** 3, le * (s - 2 * s ** 2 + s ** 3),
                  3 * s ** 2 - 2 * s ** 3, le * (-s ** 2 + s ** 3)])
    b = np.array([-6 + 12 * s, le * (-4 + 6 * s), 6 - 12 * s, le * (-2 + 6 * s)]) / le ** 2
    return n, b


class Beam:
    def __init__(self, nodes):
        self.nodes = np.asarray(nodes, float)
        self.ne = len(self.nodes) - 1
        self.ndof = 2 * len(self.nodes)

    def element_of(self, x):
        i = int(np.searchsorted(self.nodes, x, side="right") - 1)
        return min(max(i, 0), self.ne - 1)

    def _integrate(self, mat, a, b, fun_density, kind):
        """Add int_a^b over every element it overlaps (exact Gauss quadrature)."""
        if b <= a:
            return
        e0, e1 = self.element_of(a), self.element_of(b - 1e-12)
        for e in range(e0, e1 + 1):
            xa, xb = self.nodes[e], self.nodes[e + 1]
            lo, hi = max(a, xa), min(b, xb)
            if hi <= lo:
                continue
            le = xb - xa
            dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
            for g, w in zip(GAUSS_X, GAUSS_W):
                x = 0.5 * (lo + hi) + 0.5 * (hi - lo) * g
                wt = 0.5 * (hi - lo) * w * fun_density(x)
                n, bb = hermite((x - xa) / le, le)
                v = n if kind == "m" else bb
                mat[np.ix_(dofs, dofs)] += wt * np.outer(v, v)

    def assemble(self, mass_segments, point_masses, ei_segments):
        k = np.zeros((self.ndof, self.ndof))
        m = np.zeros((self.ndof, self.ndof))
        for (a, b, ei) in ei_segments:
            self._integrate(k, a, b, lambda x, ei=ei: ei, "k")
        for (a, b, d0, d1) in mass_segments:
            self._integrate(m, a, b, lambda x, a=a, b=b, d0=d0, d1=d1:
                            d0 + (d1 - d0) * (x - a) / (b - a), "m")
        for (mass, x) in point_masses:
            e = self.element_of(x)
            xa, xb = self.nodes[e], self.nodes[e + 1]
            n, _ = hermite((x - xa) / (xb - xa), xb - xa)
            dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
            m[np.ix_(dofs, dofs)] += mass * np.outer(n, n)
        self.k, self.m = k, m
        return k, m

    def rigid_vectors(self, x_ref):
        t = np.zeros(self.ndof)
        r = np.zeros(self.ndof)
        t[0::2] = 1.0
        r[0::2] = self.nodes - x_ref
        r[1::2] = 1.0
        return t, r

    def elastic_modes(self):
        """Free-free modes with the rigid-body subspace deflated exactly.

        The elastic modes are sought in the M-orthogonal complement of rigid
        translation and rotation (a basis Z of the null space of R^T M), so they are
        orthogonal to both to rounding error; K Z u = w^2 M Z u is then solved by
        Cholesky reduction.  Returns (w^2 ascending, mode vectors as columns).
        """
        t, r = self.rigid_vectors(0.0)
        c = np.vstack([t, r]) @ self.m
        _, _, vt = np.linalg.svd(c)
        z = vt[2:].T
        kr = z.T @ self.k @ z
        mr = z.T @ self.m @ z
        lchol = np.linalg.cholesky(0.5 * (mr + mr.T))
        linv = np.linalg.inv(lchol)
        a = linv @ kr @ linv.T
        w2, u = np.linalg.eigh(0.5 * (a + a.T))
        return w2, z @ (linv.T @ u)

    def rigid_residual(self):
        """max |K r| / (|K| |r|) over rigid translation and rotation (should be ~0)."""
        t, r = self.rigid_vectors(0.5 * self.nodes[-1])
        kn = np.linalg.norm(self.k, 2)
        return max(np.linalg.norm(self.k @ v) / (kn * np.linalg.norm(v)) for v in (t, r))

    def deflection(self, vec, x):
        e = self.element_of(x)
        xa, xb = self.nodes[e], self.nodes[e + 1]
        n, _ = hermite((x - xa) / (xb - xa), xb - xa)
        return float(n @ vec[2 * e:2 * e + 4])


def mesh_nodes():
    key = set(BODY_STATIONS) | {GIMBAL_STATION, ATTITUDE_SENSOR_STATION, FLOW_SENSOR_STATION}
    for (x0, x1, *_r) in EI_SEGMENTS:
        key |= {x0, x1}
    key = sorted(round(k, 6) for k in key if 0.0 <= k <= BODY_LENGTH)
    grid = list(np.linspace(0.0, BODY_LENGTH, 161))
    nodes = list(key)
    for g in grid:
        if min(abs(g - k) for k in key) > 0.2:
            nodes.append(float(g))
    return np.array(sorted(nodes))


def output_stations():
    pts = set(round(0.5 * i, 6) for i in range(int(BODY_LENGTH / 0.5) + 1))
    pts |= set(round(s, 6) for s in BODY_STATIONS)
    pts |= {GIMBAL_STATION, ATTITUDE_SENSOR_STATION, FLOW_SENSOR_STATION}
    pts = sorted(p for p in pts if 0.0 <= p <= BODY_LENGTH)
    out = []
    for p in pts:            # drop grid points closer than 5 cm to a kept point
        if out and p - out[-1] < 0.05:
            if p in BODY_STATIONS or p == GIMBAL_STATION:
                out[-1] = p
            continue
        out.append(p)
    return out


# ----------------------------------------------------------------------------
# 8b. Bending moments of the modes (mode-displacement method) and load stations
#     M(x, t) = sum_i M_i(x) eta_i(t),  M_i = EI Y_i''  (Y_i(gimbal) = 1, eta_i the
#     modal deflection at the gimbal).  What is written is M_i by the force method:
#     the inertia loads w_i^2 m Y_i of the free vibration integrated twice from the
#     free nose (shear, then moment; point masses as jumps in shear), which equals
#     EI Y_i'' for the exact mode and is one to two orders more accurate than the FE
#     curvature EI Y_h'' (piecewise linear, jumping at nodes, blind to the EI jumps
#     inside elements; kept as the independent check); docs §13.
# ----------------------------------------------------------------------------
# (name, x from the tip (m), description, source tag).  Layout stations (x = (4240 - STA)
# 0.0254 m, tip at STA 4240 [EST]) are the data sheet's [CP] values used in §5 above.
LOAD_STATIONS = [
    ("flow_sensor", FLOW_SENSOR_STATION,
     "Q-ball flow-angle sensor on the escape-tower nose (the bands' control.flow_sensor_station_m)",
     "EST"),
    ("instrument_unit", sta(3240.56),
     "instrument unit, mid-height of the IU ring (STA 3222.56-3258.56) between the S-IVB "
     "forward skirt and the SLA: the flown vehicle's guidance platform", "CP"),
    ("sii_sivb_interstage", sta(2746.5),
     "S-IVB aft skirt / S-II-S-IVB interstage joint (STA 2746.5, S-IVB separation plane), top of "
     "the 6.6-to-10.1-m flare", "CP"),
    ("sic_sii_interstage", sta(1760.0),
     "S-II aft skirt / S-IC-S-II interstage joint (STA 1760, second separation plane), near the "
     "peak of the first mode's moment", "CP"),
    ("sic_lox_tank_aft", X_SIC_LOX_CYL_BOT,
     "S-IC LOX tank aft end / intertank forward joint (STA 912), just aft of the peak of the "
     "second mode's moment", "CP"),
    ("sic_intertank", 0.5 * (X_SIC_LOX_CYL_BOT + X_SIC_RP1_CYL_TOP),
     "S-IC intertank, mid-height (STA 757; intertank STA 602-912) between the LOX and RP-1 tanks",
     "CP"),
    ("sic_thrust_structure", X_SIC_RP1_CYL_BOT,
     "S-IC thrust structure / RP-1 tank aft skirt joint (STA 365), top of the thrust structure",
     "CP"),
]


def load_stations_json():
    return [{"name": n, "station_m": round(x, 4), "description": d, "source": s}
            for (n, x, d, s) in LOAD_STATIONS]


def moment_stations(out_x):
    """Stations of the bending-moment tables: the shape's output stations plus the named
    load stations (so that the value there is tabulated, not interpolated)."""
    xs = set(round(x, 4) for x in out_x) | set(round(x, 4) for (_, x, _, _) in LOAD_STATIONS)
    return sorted(xs)


def _elements(nodes, xs, side):
    """Element of each x; side 'left' takes the element ending at a node, 'right' the one
    starting there."""
    e = np.searchsorted(nodes, xs, side=side) - 1
    return np.clip(e, 0, len(nodes) - 2)


def _hermite_many(beam, vec, xs, elems, deriv):
    xa = beam.nodes[elems]
    le = beam.nodes[elems + 1] - xa
    s = (xs - xa) / le
    if deriv == 0:
        n = [1 - 3 * s ** 2 + 2 * s ** 3, le * (s - 2 * s ** 2 + s ** 3),
             3 * s ** 2 - 2 * s ** 3, le * (-s ** 2 + s ** 3)]
    else:
        n = [(-6 + 12 * s) / le ** 2, (-4 + 6 * s) / le, (6 - 12 * s) / le ** 2, (-2 + 6 * s) / le]
    d = [vec[2 * elems + k] for k in range(4)]
    return sum(nk * dk for nk, dk in zip(n, d))


def beam_deflections(beam, vec, xs):
    xs = np.asarray(xs, float)
    return _hermite_many(beam, vec, xs, _elements(beam.nodes, xs, "right"), 0)


def ei_values(pieces, xs, side):
    """EI of the contiguous pieces of ei_pieces() at xs (side: which limit at a piece end)."""
    assert all(abs(p[1] - q[0]) < 1e-9 for p, q in zip(pieces[:-1], pieces[1:]))
    starts = np.array([p[0] for p in pieces])
    vals = np.array([p[2] for p in pieces])
    i = np.clip(np.searchsorted(starts, xs, side=side) - 1, 0, len(pieces) - 1)
    return vals[i]


def curvature_moment(beam, vec, xs, pieces):
    """EI Y_h'' of the FE mode: the FE curvature is linear in each element and jumps at
    nodes, EI jumps at its piece ends (not all of them nodes); the two one-sided limits
    are averaged (one-sided at the ends of the beam)."""
    xs = np.asarray(xs, float)
    left = ei_values(pieces, xs, "left") * _hermite_many(beam, vec, xs, _elements(beam.nodes, xs, "left"), 2)
    right = ei_values(pieces, xs, "right") * _hermite_many(beam, vec, xs, _elements(beam.nodes, xs, "right"), 2)
    out = 0.5 * (left + right)
    out[xs <= beam.nodes[0]] = right[xs <= beam.nodes[0]]
    out[xs >= beam.nodes[-1]] = left[xs >= beam.nodes[-1]]
    return out


def line_density(segs, xs):
    xs = np.asarray(xs, float)
    out = np.zeros_like(xs)
    for (a, b, d0, d1) in segs:
        inside = (xs >= a) & (xs < b)
        out += np.where(inside, d0 + (d1 - d0) * (xs - a) / (b - a), 0.0)
    return out


def force_method_moment(beam, vec, omega2, segs, pts, xs):
    """Bending moment of the free vibration of the FE mode by the force method.

    M'' = w^2 m Y (the inertia load of the vibrating beam), M(0) = M'(0) = 0 at the free
    nose, a point mass m_p adding w^2 m_p Y(x_p) to the shear M' as it is passed.  The
    integration runs over intervals between every FE node, mass-segment end, point mass
    and requested station; in each the load is a polynomial of degree 4 (linear density
    times Hermite cubic), so 5-point Gauss gives shear and moment exactly.  Returns
    (M at xs, shear aft of the tail, moment at the tail): the last two vanish when the
    mode is orthogonal to rigid translation and rotation.
    """
    xs = np.asarray(xs, float)
    length = beam.nodes[-1]
    bps = set(beam.nodes.tolist()) | set(xs.tolist())
    for (a, b, _, _) in segs:
        bps |= {a, b}
    for (_, x) in pts:
        bps.add(x)
    bps = np.array(sorted(x for x in bps if 0.0 <= x <= length))
    a, b = bps[:-1], bps[1:]
    h = b - a
    gx = 0.5 * (a + b)[:, None] + 0.5 * h[:, None] * GAUSS_X[None, :]
    gw = 0.5 * h[:, None] * GAUSS_W[None, :]
    q = omega2 * line_density(segs, gx.ravel()) * beam_deflections(beam, vec, gx.ravel())
    q = q.reshape(gx.shape)
    iq = np.sum(gw * q, axis=1)                        # int_a^b q
    iq1 = np.sum(gw * (b[:, None] - gx) * q, axis=1)   # int_a^b (b - xi) q
    jumps = np.zeros(len(bps))
    for (mp, x) in pts:
        k = int(np.searchsorted(bps, x))
        jumps[k] += omega2 * mp * float(beam_deflections(beam, vec, [x])[0])
    # shear just aft of breakpoint k, and the moment at every breakpoint
    v_plus = np.cumsum(jumps) + np.concatenate([[0.0], np.cumsum(iq)])
    m_bp = np.concatenate([[0.0], np.cumsum(v_plus[:-1] * h + iq1)])
    idx = np.searchsorted(bps, xs)
    return m_bp[idx], float(v_plus[-1]), float(m_bp[-1])


def moment_energy(beam, vec, omega2, segs, pts, pieces):
    """(int M_f^2/EI dx, int EI (Y_h'')^2 dx) by 7-point Gauss on intervals between FE
    nodes, EI piece ends, mass-segment ends and point masses (both exact there)."""
    bx = set(beam.nodes.tolist()) | {p[0] for p in pieces} | {p[1] for p in pieces}
    for (a, b, _, _) in segs:
        bx |= {a, b}
    for (_, x) in pts:
        bx.add(x)
    bx = np.array(sorted(x for x in bx if 0.0 <= x <= beam.nodes[-1]))
    a, b = bx[:-1], bx[1:]
    g7, w7 = np.polynomial.legendre.leggauss(7)
    gx = (0.5 * (a + b)[:, None] + 0.5 * (b - a)[:, None] * g7[None, :]).ravel()
    gw = (0.5 * (b - a)[:, None] * w7[None, :]).ravel()
    ei = ei_values(pieces, gx, "right")
    mf, _, _ = force_method_moment(beam, vec, omega2, segs, pts, gx)
    curv = _hermite_many(beam, vec, gx, _elements(beam.nodes, gx, "right"), 2)
    return float(np.sum(gw * mf ** 2 / ei)), float(np.sum(gw * ei * curv ** 2))


def moment_table(m_values):
    """6 significant digits; values below 1e-9 of the peak (the rounding residue at the
    free ends) are written as 0 so the bytes do not depend on the last bits of LAPACK."""
    peak = float(np.max(np.abs(m_values)))
    return [0.0 if abs(v) < 1e-9 * peak else sig(float(v)) for v in m_values]


def refined_nodes(nodes, split):
    """The mesh with every element split in `split` equal parts (for convergence checks)."""
    out = [nodes[0]]
    for a, b in zip(nodes[:-1], nodes[1:]):
        out.extend(a + (b - a) * k / split for k in range(1, split + 1))
    out[-1] = nodes[-1]
    return np.array(out)


def modes_on_mesh(nodes, segs, pts, count, mx):
    """The `count` lowest elastic modes of one band's mass model on another mesh, normalized to
    1 at the gimbal, with their force-method and FE-curvature moments at the stations mx."""
    beam = Beam(nodes)
    beam.assemble(segs, pts, ei_pieces())
    w2, vecs = beam.elastic_modes()
    gim_dof = 2 * int(np.argmin(np.abs(beam.nodes - GIMBAL_STATION)))
    out = []
    for j in range(count):
        v = vecs[:, j] / vecs[gim_dof, j]
        mf, _, _ = force_method_moment(beam, v, float(w2[j]), segs, pts, mx)
        out.append({"omega2": float(w2[j]), "vec": v, "mx": mx, "m_force": mf,
                    "m_curv": curvature_moment(beam, v, mx, ei_pieces())})
    return out


# ----------------------------------------------------------------------------
# 9. Control law (lead's decision 6)
# ----------------------------------------------------------------------------
A0_GAIN = 0.9        # rad/rad [NS ?]
A1_GAIN = 0.69       # s       [NS ?]
# rad/rad [EST]: CR-326's flow-angle channel (AS-506 had none). Larger values (0.15 and up)
# drive the path (drift) root unstable at 30 s: load relief trades drift for load.
B0_GAIN = 0.05
W_ACT = 2.0 * math.pi * 10.0      # rad/s, actuator (zeta 0.7) [EST]
W_FILT = 2.0 * math.pi * 1.0      # rad/s, shaping (bending) filter (zeta 0.5) [EST]; 4 Hz let mode 1 go unstable


def control_polynomial():
    factors = [[1.0, 1.0 / 200.0], [1.0, 1.0 / 100.0],
               [1.0, 2.0 * 0.7 / W_ACT, 1.0 / W_ACT ** 2],
               [1.0, 2.0 * 0.5 / W_FILT, 1.0 / W_FILT ** 2]]
    poly = np.array([1.0])
    for f in factors:                      # ascending powers of s
        poly = np.convolve(poly, np.array(f))
    return [float(c) for c in poly]


# CR-326 Table I (first row's flight time is 30 s; OCR reads 40 twice).
RK4 = {
    30.0: (0.0005, 0.02, 0.001, 0.75, 0.004),
    40.0: (0.0005, 0.02, 0.001, 0.60, 0.004),
    50.0: (0.0005, 0.02, 0.001, 0.50, 0.004),
    60.0: (0.0005, 0.02, 0.001, 0.45, 0.003),
    70.0: (0.0005, 0.03, 0.001, 0.40, 0.003),
    80.0: (0.0005, 0.03, 0.001, 0.40, 0.004),
    90.0: (0.0005, 0.04, 0.001, 0.35, 0.004),
    100.0: (0.0005, 0.05, 0.001, 0.35, 0.004),
}
# CR-326 Table II (50-s band: 45 to 60 s, OCR reads "55 to 60").
WIND_WINDOWS = {
    50.0: (45.0, 60.0, 3594.0, 7104.0, 8.33),
    60.0: (55.0, 70.0, 5787.0, 10200.0, 12.5),
    70.0: (65.0, 80.0, 8573.0, 13940.0, 12.5),
    80.0: (75.0, 90.0, 11987.0, 18361.0, 12.5),
    90.0: (85.0, 92.5, 16063.0, 19525.0, 12.5),
}


# ----------------------------------------------------------------------------
# 10. One band
# ----------------------------------------------------------------------------
def sig(x, n=6):
    if x == 0.0:
        return 0.0
    return float("%.*g" % (n, x))


def mass_model(t, axial_accel):
    """Mass distribution at flight time t.  Returns (segments, points, info)."""
    m_band = table_mass(t)
    consumed = MP_MASS[0] - m_band
    lox = LOX_0 - consumed * OF_SIC / (1.0 + OF_SIC)
    rp1 = RP1_0 - consumed / (1.0 + OF_SIC)
    # non-S-IC-propellant items are scaled so the total equals the band mass
    others = sum(m for (_, m, _, _, _) in STRUCTURE_ITEMS)
    scale = (MP_MASS[0] - LOX_0 - RP1_0) / others
    tank_a = slosh_tank(rp1, RHO_RP1, X_RP1_BOTTOM, axial_accel)   # tank A: aft (RP-1)
    tank_b = slosh_tank(lox, RHO_LOX, X_LOX_BOTTOM, axial_accel)   # tank B: fwd (LOX)
    segs, pts = [], []
    for (_, m, x0, x1, _) in STRUCTURE_ITEMS:
        if x1 > x0:
            d = m * scale / (x1 - x0)
            segs.append((x0, x1, d, d))
        else:
            pts.append((m * scale, x0))
    for tank in (tank_a, tank_b):
        segs.extend(fixed_liquid_segments(tank))
        pts.append((tank["mass_kg"], tank["station_m"]))
    info = {"lox_kg": lox, "rp1_kg": rp1, "scale": scale, "tank_a": tank_a, "tank_b": tank_b}
    return segs, pts, info


def distribution_moments(segs, pts, x_ref=None):
    m0 = m1 = 0.0
    for (a, b, d0, d1) in segs:
        # linear density: mass and first moment exactly
        m0 += 0.5 * (d0 + d1) * (b - a)
        m1 += (b - a) * (d0 * (2 * a + b) + d1 * (a + 2 * b)) / 6.0
    for (m, x) in pts:
        m0 += m
        m1 += m * x
    cg = m1 / m0
    ref = cg if x_ref is None else x_ref
    i2 = 0.0
    for (a, b, d0, d1) in segs:
        xs = 0.5 * (a + b) + 0.5 * (b - a) * GAUSS_X
        ws = 0.5 * (b - a) * GAUSS_W
        i2 += float(np.sum(ws * (d0 + (d1 - d0) * (xs - a) / (b - a)) * (xs - ref) ** 2))
    for (m, x) in pts:
        i2 += m * (x - ref) ** 2
    return m0, cg, i2


def build_band(t, traj, beam, out_x):
    h = round(traj.altitude(t), 1)
    _, p, rho, a = us76(h)
    mach = sig(traj.velocity(t) / a, 6)
    u = mach * a
    q = 0.5 * rho * u * u
    m = table_mass(t)
    f = thrust(p)
    drag = axial_force_coefficient(mach) * q * S_REF
    ax = (f - drag) / m
    segs, pts, info = mass_model(t, ax)
    m_dist, cg_dist, i_dist = distribution_moments(segs, pts)
    beam.assemble(segs, pts, ei_pieces())
    w2, vecs = beam.elastic_modes()
    tvec, rvec = beam.rigid_vectors(cg_dist)
    gim_dof = 2 * int(np.argmin(np.abs(beam.nodes - GIMBAL_STATION)))
    assert abs(beam.nodes[gim_dof // 2] - GIMBAL_STATION) < 1e-9
    modes = []
    mx = moment_stations(out_x)
    pieces = ei_pieces()
    for j in (0, 1):           # the two lowest elastic modes (rigid modes deflated)
        v = vecs[:, j] / vecs[gim_dof, j]
        gm = float(v @ beam.m @ v)
        ys = [beam.deflection(v, x) for x in out_x]
        m_force, v_end, m_end = force_method_moment(beam, v, float(w2[j]), segs, pts, mx)
        modes.append({
            "omega2": float(w2[j]), "vec": v, "gm": gm, "ys": ys,
            "orth_t": float(tvec @ beam.m @ v) / math.sqrt(m_dist * gm),
            "orth_r": float(rvec @ beam.m @ v) / math.sqrt(i_dist * gm),
            "mx": mx, "m_force": m_force, "m_curv": curvature_moment(beam, v, mx, pieces),
            "v_end": v_end, "m_end": m_end,
        })
    rigid_res = beam.rigid_residual()
    mass_matrix = beam.m.copy()
    band = {
        "flight_time_s": t, "valid_from_s": t - 5.0, "valid_to_s": t + 5.0,
        "altitude_m": h, "mach": mach,
        "velocity_mps": sig(u, 10), "dynamic_pressure_pa": sig(q, 10),
        "density_kgpm3": sig(rho, 10), "speed_of_sound_mps": sig(a, 10),
        "mass_kg": sig(m), "pitch_inertia_kgm2": sig(table_inertia(t)),
        "cg_station_m": sig(table_cg(t)), "thrust_n": sig(f),
        "swivel_thrust_fraction": SWIVEL_FRACTION, "gimbal_station_m": GIMBAL_STATION,
        "gravity_mps2": G0, "axial_acceleration_mps2": sig(ax),
        "bending_modes": [
            {"frequency_hz": sig(math.sqrt(md["omega2"]) / (2 * math.pi)),
             "damping_ratio": BENDING_DAMPING,
             "generalized_mass_kg": sig(md["gm"]),
             "shape": {"stations_m": [round(x, 4) for x in out_x],
                       "deflections": [round(y, 6) + 0.0 for y in md["ys"]]},
             "bending_moment": {"stations_m": md["mx"], "moment_nm": moment_table(md["m_force"])}}
            for md in modes],
        "slosh_modes": [
            {"mass_kg": sig(tk["mass_kg"]), "station_m": sig(tk["station_m"]),
             "frequency_hz": sig(tk["frequency_hz"]), "damping_ratio": SLOSH_DAMPING}
            for tk in (info["tank_a"], info["tank_b"])],
        "control": {"a0": A0_GAIN, "a1_s": A1_GAIN, "b0": B0_GAIN,
                    "abar": [sig(c) for c in control_polynomial()],
                    "attitude_sensor_station_m": ATTITUDE_SENSOR_STATION,
                    "flow_sensor_station_m": FLOW_SENSOR_STATION},
        "engine": {"mass_kg": 0.0, "first_moment_kgm": 0.0, "inertia_kgm2": 0.0},
        "rk4_schedule": dict(zip(["dt1_s", "t1_s", "dt2_s", "t2_s", "dt3_s"], RK4[t])),
    }
    if t in WIND_WINDOWS:
        w = WIND_WINDOWS[t]
        band["wind_window"] = {"from_s": w[0], "to_s": w[1], "altitude_from_m": w[2],
                               "altitude_to_m": w[3], "response_increment_m": w[4]}
    diag = {"t": t, "h": h, "p": p, "rho": rho, "a": a, "mach": mach, "u": u, "q": q,
            "m": m, "thrust": f, "drag": drag, "ax": ax, "pitch_deg": traj.pitch_deg(t),
            "hdot": traj.climb_rate(t), "hddot": traj.vertical_acceleration(t),
            "m_dist": m_dist, "cg_dist": cg_dist, "i_dist": i_dist, "modes": modes,
            "rigid_res": rigid_res, "mass_matrix": mass_matrix, "info": info, "segs": segs, "pts": pts}
    return band, diag


# ----------------------------------------------------------------------------
# 11. JSON writer (objects indented, number arrays on one line)
# ----------------------------------------------------------------------------
def fmt_number(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if not math.isfinite(x):
        raise ValueError("non-finite number in catalog")
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(float(x))


def to_json(obj, indent=0):
    pad = "  " * indent
    if isinstance(obj, dict):
        items = ['%s  %s: %s' % (pad, json.dumps(k), to_json(v, indent + 1)) for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list):
        if all(isinstance(v, (int, float)) for v in obj):
            return "[" + ", ".join(fmt_number(v) for v in obj) + "]"
        if all(isinstance(v, str) for v in obj):
            return "[\n" + ",\n".join(pad + "  " + json.dumps(v) for v in obj) + "\n" + pad + "]"
        return "[\n" + ",\n".join(pad + "  " + to_json(v, indent + 1) for v in obj) + "\n" + pad + "]"
    if isinstance(obj, str):
        return json.dumps(obj)
    return fmt_number(obj)


DESCRIPTION = (
    "Saturn C-5 without fins after NASA CR-326 (Blackburn & St. John, 1965): eight "
    "frozen-coefficient bands at 30-100 s flight time, each valid +/-5 s, with two "
    "free-free bending modes (Hermite finite-element beam), two S-IC slosh modes "
    "(tank A = aft RP-1, tank B = forward LOX) and CR-326's attitude + flow-angle "
    "control law.  CR-326's timing (M = 1.345 at 70 s, the conic-region penetration "
    "times of its Sec. III.B), Table II altitudes and Table I step schedule are kept; "
    "mass, thrust, pitch programme and stage layout are AS-506 public figures and "
    "estimates, and the bending stiffness, b0 and control/actuator polynomial are "
    "estimates (see docs/catalog/saturn-c5-like.md; generated by "
    "scripts/catalog/build_saturn_c5_like.py).")

SOURCES = [
    "NASA CR-326 (1965), Blackburn & St. John, 'Effects and importance of penetration and "
    "growth of lift on space vehicle response': Sec. III.B timing (M 1.345 at 70 s), "
    "Table I (RK4 steps), Table II (altitude bands), App. I (equations of motion, control law)",
    "U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF)",
    "MPR-SAT-FE-69-9, Saturn V launch vehicle flight evaluation report AS-506 (masses, thrust, "
    "pitch programme), as transcribed by Orbitlab docs/VALIDATION.md",
    "DLR-SL/SaturnV-CPACS cpacs/saturnV.xml (stations and diameters)",
    "NASSP FCC.cpp / LVDC.cpp (S-IC attitude gains a0 = 0.9, a1 = 0.69 s; unverified)",
    "Abramson (ed.), NASA SP-106 (1966), The dynamic behavior of liquids in moving containers "
    "(flat-bottom cylinder slosh model)",
    "shared/data/saturn-v-public-data.md (project data sheet: AS-506 mass-property, trajectory "
    "and slosh estimates)",
]


def build(quiet=False):
    traj = Trajectory()
    beam = Beam(mesh_nodes())
    out_x = output_stations()
    bands, diags = [], []
    for t in FLIGHT_TIMES:
        b, d = build_band(t, traj, beam, out_x)
        bands.append(b)
        diags.append(d)
    doc = {
        "name": "saturn-c5-like",
        "description": DESCRIPTION,
        "sources": SOURCES,
        "body": {"stations_m": BODY_STATIONS, "radii_m": BODY_RADII},
        "stations": load_stations_json(),
        "bands": bands,
    }
    return doc, traj, beam, out_x, diags


# ----------------------------------------------------------------------------
# 12. Self-check
# ----------------------------------------------------------------------------
class Checker:
    def __init__(self, quiet):
        self.quiet, self.failed = quiet, 0

    def __call__(self, ok, what):
        if not ok:
            self.failed += 1
        if not self.quiet or not ok:
            print("  [%s] %s" % ("ok" if ok else "FAIL", what))


def self_check(doc, traj, beam, out_x, diags, quiet=False):
    chk = Checker(quiet)
    print("self-check:")
    bands = doc["bands"]
    by_t = {b["flight_time_s"]: b for b in bands}
    # timing at 70 s (CR-326 Sec. III.B)
    b70 = by_t[70.0]
    u70 = b70["velocity_mps"]
    chk(abs(b70["mach"] - 1.345) < 1e-12 and abs(u70 - 401.699) < 0.01,
        "M(70 s) = %.6f, U(70 s) = %.4f m/s (CR-326: 1.345, 401.699)" % (b70["mach"], u70))
    xs = doc["body"]["stations_m"]
    rs = doc["body"]["radii_m"]
    conic_starts = [xs[i] for i in range(len(xs) - 1) if rs[i + 1] != rs[i]]
    conic_ends = [xs[i + 1] for i in range(len(xs) - 1) if rs[i + 1] != rs[i]]
    taus = [x / u70 for x in conic_starts]
    want = [0.0, 0.0216, 0.0500, 0.0930]
    chk(len(taus) == 4 and all(abs(a - b) < 5e-5 for a, b in zip(taus, want)),
        "conic regions meet the gust at tau = %s s (CR-326: 0, 0.0216, 0.0500, 0.0930)"
        % ", ".join("%.4f" % x for x in taus))
    chk(abs(conic_ends[-1] / u70 - 0.1065) < 5e-5,
        "pure penetration ends at %.4f s (0.1065)" % (conic_ends[-1] / u70))
    chk(abs(xs[-1] / u70 - 0.2629) < 5e-5, "total immersion %.4f s (0.2629)" % (xs[-1] / u70))
    # Table II altitudes
    err = max(abs(traj.altitude(t) - h) for t, h in zip(TABLE_II_T, TABLE_II_H))
    chk(err < 1.0, "h(t) reproduces Table II to %.2e m" % err)
    for b in bands:
        if "wind_window" in b:
            w = b["wind_window"]
            e1 = abs(traj.altitude(w["from_s"]) - w["altitude_from_m"])
            e2 = abs(traj.altitude(w["to_s"]) - w["altitude_to_m"])
            chk(e1 < 1.0 and e2 < 1.0, "band %g s wind window %g-%g s <-> %g-%g m"
                % (b["flight_time_s"], w["from_s"], w["to_s"], w["altitude_from_m"], w["altitude_to_m"]))
    chk(traj.altitude(30.0) > 0.0 and traj.vertical_acceleration(30.0) > 0.0,
        "h(30 s) = %.0f m > 0, vertical acceleration %.2f-%.2f m/s^2 over 30-100 s"
        % (traj.altitude(30.0), traj.vertical_acceleration(30.0), traj.vertical_acceleration(100.0)))
    # U = M a, q = rho U^2/2, from the stored numbers and from US-1976 at the stored altitude
    worst = 0.0
    for b in bands:
        _, _, rho, a = us76(b["altitude_m"])
        e = [abs(b["velocity_mps"] / (b["mach"] * b["speed_of_sound_mps"]) - 1),
             abs(b["dynamic_pressure_pa"] / (0.5 * b["density_kgpm3"] * b["velocity_mps"] ** 2) - 1),
             abs(b["speed_of_sound_mps"] / a - 1), abs(b["density_kgpm3"] / rho - 1)]
        worst = max(worst, max(e))
    chk(worst < 1e-6, "U = M a(h), q = rho(h) U^2/2 and US-1976 rho, a hold to %.1e" % worst)
    machs = [b["mach"] for b in bands]
    fine = [traj.mach(t) for t in np.arange(25.0, 105.01, 0.5)]
    chk(all(np.diff(machs) > 0) and all(np.diff(fine) > 0), "Mach monotone: %s"
        % ", ".join("%.3f" % m for m in machs))
    t_sonic = [t for t, m in zip(np.arange(25.0, 105.01, 0.5), fine) if m >= 1.0][0]
    chk(machs[0] < 1 and machs[1] < 1 and machs[2] < 1 and 58.0 <= t_sonic <= 66.0,
        "subsonic at 30-50 s, Mach 1 at %.1f s" % t_sonic)
    # bending frequencies
    f1 = [b["bending_modes"][0]["frequency_hz"] for b in bands]
    f2 = [b["bending_modes"][1]["frequency_hz"] for b in bands]
    chk(1.0 <= f1[0] <= 1.2, "f1(30 s) = %.3f Hz in 1.0-1.2" % f1[0])
    chk(1.1 <= f1[-1] <= 2.1, "f1(100 s) = %.3f Hz (+%.0f %% over 30 s; the mass model bounds the "
        "30-100 s rise to about +19 %%, see doc)" % (f1[-1], 100 * (f1[-1] / f1[0] - 1)))
    chk(all(np.diff(f1) > 0) and all(np.diff(f2) > 0), "f1, f2 rise with flight time")
    chk(all(b > 1.5 * a for a, b in zip(f1, f2)), "f2/f1 >= 1.5: %s" %
        ", ".join("%.2f" % (b / a) for a, b in zip(f1, f2)))
    rig = max(d["rigid_res"] for d in diags)
    chk(rig < 1e-12, "rigid translation and rotation are in the null space of K (%.1e); deflated" % rig)
    # mode shapes: nodes (zero crossings) 2 and 3, normalization, generalized mass
    ok_nodes = ok_norm = ok_gm = ok_orth = True
    worst_orth = 0.0
    gi = out_x.index(GIMBAL_STATION)
    for b, d in zip(bands, diags):
        for k, (mode, md) in enumerate(zip(b["bending_modes"], d["modes"])):
            ys = np.array(mode["shape"]["deflections"])
            crossings = int(np.sum(np.diff(np.sign(ys[np.abs(ys) > 1e-9])) != 0))
            ok_nodes &= crossings == k + 2
            ok_norm &= abs(ys[gi] - 1.0) < 1e-12
            gm_check = float(md["vec"] @ d["mass_matrix"] @ md["vec"])
            ok_gm &= abs(mode["generalized_mass_kg"] / gm_check - 1) < 1e-5
            worst_orth = max(worst_orth, abs(md["orth_t"]), abs(md["orth_r"]))
    ok_orth = worst_orth < 1e-10
    chk(ok_nodes, "mode 1 has 2 nodes and mode 2 has 3 nodes in every band (global modes)")
    chk(ok_norm, "shapes are 1 at the gimbal (%.1f m)" % GIMBAL_STATION)
    chk(ok_gm, "generalized mass = int m Y^2 with that normalization")
    chk(ok_orth, "orthogonal to rigid translation and rotation (incl. slosh masses): %.1e" % worst_orth)
    # quadrature check of T_m from the tabulated shape and a lumped-mass integral
    d70 = diags[4]
    mode = by_t[70.0]["bending_modes"][0]
    yfun = lambda x: float(np.interp(x, mode["shape"]["stations_m"], mode["shape"]["deflections"]))
    tm = 0.0
    for (a, bb, d0, d1) in d70["segs"]:
        xs_ = np.linspace(a, bb, 41)
        dens = d0 + (d1 - d0) * (xs_ - a) / (bb - a)
        vals = dens * np.array([yfun(x) for x in xs_]) ** 2
        tm += float(np.sum(0.5 * (vals[1:] + vals[:-1]) * np.diff(xs_)))
    tm += sum(mm * yfun(x) ** 2 for (mm, x) in d70["pts"])
    chk(abs(tm / mode["generalized_mass_kg"] - 1) < 0.01,
        "T_1(70 s) from the tabulated shape: %.4e vs %.4e kg" % (tm, mode["generalized_mass_kg"]))
    # mass and c.g. of the distribution vs the band
    worst_m = max(abs(d["m_dist"] / b["mass_kg"] - 1) for b, d in zip(bands, diags))
    worst_cg = max(abs(d["cg_dist"] - b["cg_station_m"]) for b, d in zip(bands, diags))
    chk(worst_m < 1e-5, "distribution mass = band mass to %.1e" % worst_m)
    chk(worst_cg < 0.02 * 77.0, "distribution c.g. within %.3f m of the band c.g. (< 2 %%)" % worst_cg)
    worst_i = max(abs(d["i_dist"] / b["pitch_inertia_kgm2"] - 1) for b, d in zip(bands, diags))
    chk(worst_i < 0.15, "distribution pitch inertia within %.1f %% of the data sheet (+/-15 %%)"
        % (100 * worst_i))
    # slosh
    fs = [(b["slosh_modes"][0]["frequency_hz"], b["slosh_modes"][1]["frequency_hz"]) for b in bands]
    chk(all(0.25 < a < 0.7 and 0.25 < c < 0.7 for a, c in fs), "slosh frequencies in 0.25-0.7 Hz")
    chk(all(b["slosh_modes"][0]["station_m"] > b["slosh_modes"][1]["station_m"] for b in bands),
        "slosh mode 1 (tank A, RP-1) aft of mode 2 (tank B, LOX)")
    # CR-326 Sec. III.B: mode 1 is negative over region 4 (Fig. 5), mode 2 over regions
    # 1 and 2 (Fig. 6); the region's growth-function sign is that of int R R' Y dx.
    def region_signs(mode):
        out = []
        for i in range(len(xs) - 1):
            if rs[i + 1] == rs[i]:
                continue
            xx = np.linspace(xs[i], xs[i + 1], 201)
            rr = rs[i] + (rs[i + 1] - rs[i]) * (xx - xs[i]) / (xs[i + 1] - xs[i])
            yy = np.interp(xx, mode["shape"]["stations_m"], mode["shape"]["deflections"])
            out.append(float(np.trapz(rr * yy, xx)) * (rs[i + 1] - rs[i]))
        return out
    signs = {}
    for b in bands:
        sg = lambda v: "".join("+" if x > 0 else "-" for x in v)
        signs[b["flight_time_s"]] = (sg(region_signs(b["bending_modes"][0])),
                                     sg(region_signs(b["bending_modes"][1])))
    chk(signs[70.0] == ("+++-", "--++"),
        "70 s: signs of int R R' Y over conic regions 1-4: mode 1 %s, mode 2 %s "
        "(CR-326 Figs. 5-6: +++-, --++)" % signs[70.0])
    print("  [info] region signs by band: " + ", ".join(
        "%g s %s/%s" % (t, a, c) for t, (a, c) in sorted(signs.items())))
    # control polynomial
    ab = bands[0]["control"]["abar"]
    s = 1j * 7.0
    direct = ((1 + s / 200) * (1 + s / 100) * (1 + 1.4 * s / W_ACT + s * s / W_ACT ** 2)
              * (1 + s / W_FILT + s * s / W_FILT ** 2))
    poly = sum(c * s ** k for k, c in enumerate(ab))
    chk(ab[0] == 1.0 and abs(poly / direct - 1) < 1e-5, "abar expansion (abar0 = 1) matches the factored form")
    # ---- bending moments (mode-displacement method) and load stations (docs §13) ----
    sts = doc["stations"]
    names = [s_["name"] for s_ in sts]
    chk(4 <= len(sts) <= 8 and len(set(names)) == len(names)
        and all(re.fullmatch(r"[a-z][a-z0-9]*(_[a-z0-9]+)*", n_) for n_ in names)
        and all(0.0 <= s_["station_m"] <= BODY_LENGTH and s_["source"] and s_["description"] for s_ in sts)
        and all(np.diff([s_["station_m"] for s_ in sts]) > 0),
        "%d load stations, unique snake_case names, on the body, nose to tail: %s"
        % (len(sts), ", ".join("%s %.2f m" % (s_["name"], s_["station_m"]) for s_ in sts)))
    ok_tab = True
    for b in bands:
        for mode in b["bending_modes"]:
            t_ = mode["bending_moment"]
            xs_m = t_["stations_m"]
            ok_tab &= (len(xs_m) == len(t_["moment_nm"]) and xs_m[0] == 0.0 and xs_m[-1] == BODY_LENGTH
                       and all(np.diff(xs_m) > 0) and all(s_["station_m"] in xs_m for s_ in sts))
    chk(ok_tab, "bending-moment tables: increasing stations 0-%.4f m (%d), every load station in them"
        % (BODY_LENGTH, len(bands[0]["bending_modes"][0]["bending_moment"]["stations_m"])))
    pieces = ei_pieces()
    worst_a = worst_rms = worst_end = worst_shear = worst_e = worst_k = worst_json = 0.0
    worst_curv_end = 0.0
    where_a = None
    for b, d in zip(bands, diags):
        for k, (mode, md) in enumerate(zip(b["bending_modes"], d["modes"])):
            mf, mc = md["m_force"], md["m_curv"]
            peak = float(np.max(np.abs(mf)))
            diff = np.abs(mc - mf) / peak
            if diff.max() > worst_a:
                worst_a = float(diff.max())
                where_a = (b["flight_time_s"], k + 1, md["mx"][int(np.argmax(diff))])
            worst_rms = max(worst_rms, float(np.sqrt(np.mean(diff ** 2))))
            worst_end = max(worst_end, abs(mf[0]) / peak, abs(md["m_end"]) / peak)
            worst_shear = max(worst_shear, abs(md["v_end"]) * BODY_LENGTH / peak)
            worst_curv_end = max(worst_curv_end, abs(mc[0]) / peak, abs(mc[-1]) / peak)
            ef, ek = moment_energy(beam, md["vec"], md["omega2"], d["segs"], d["pts"], pieces)
            w2t = md["omega2"] * md["gm"]
            worst_e = max(worst_e, abs(ef / w2t - 1))
            worst_k = max(worst_k, abs(ek / w2t - 1))
            # the same from the written numbers (6 digits): (2 pi f)^2 T against int M^2/EI
            # of the written table (trapezoid on the 0.5-m stations)
            xs_m = np.array(mode["bending_moment"]["stations_m"])
            mm_ = np.array(mode["bending_moment"]["moment_nm"])
            xm = 0.5 * (xs_m[1:] + xs_m[:-1])
            integ = 0.5 * (mm_[1:] ** 2 + mm_[:-1] ** 2) / ei_values(pieces, xm, "right")
            ej = float(np.sum(integ * np.diff(xs_m)))
            w2t_j = (2 * math.pi * mode["frequency_hz"]) ** 2 * mode["generalized_mass_kg"]
            worst_json = max(worst_json, abs(ej / w2t_j - 1))
    chk(worst_a < 0.05,
        "(a) force method (inertia loads w^2 m Y integrated twice from the nose, point masses as "
        "shear jumps) vs EI Y_h'': max difference %.2f %% of the mode's peak moment (%g s mode %d at "
        "%.2f m), RMS over the stations <= %.2f %%" % (100 * worst_a, where_a[0], where_a[1], where_a[2],
                                                       100 * worst_rms))
    chk(worst_end < 1e-9 and worst_shear < 1e-9,
        "(b) free ends: |M(0)|, |M(L)| <= %.1e and |V(L)| L <= %.1e of the peak (force method; "
        "EI Y_h'' leaves %.2f %% at an end)" % (worst_end, worst_shear, 100 * worst_curv_end))
    # (the FE identity int EI Y_h''^2 = v'Kv = w^2 T holds to the eigensolver's accuracy: eigh
    # resolves w^2 to eps |K|/|M| absolutely, about 1e-6 of the lowest w^2 here)
    chk(worst_e < 1e-3 and worst_k < 1e-5,
        "(c) strain = kinetic energy, int M^2/EI dx = w^2 T: force method to %.1e, FE curvature "
        "(= v'Kv) to %.1e" % (worst_e, worst_k))
    chk(worst_json < 0.01, "(c) the written tables (trapezoid on their stations) and frequencies: "
        "int M^2/EI = (2 pi f)^2 T within %.2f %%" % (100 * worst_json))
    # mesh refinement at 70 s: the same mass model with every element split in two
    d70 = diags[4]
    base = d70["modes"]
    fine = modes_on_mesh(refined_nodes(beam.nodes, 2), d70["segs"], d70["pts"], 2, base[0]["mx"])
    conv = []
    for k in (0, 1):
        mf2 = fine[k]["m_force"]
        peak = float(np.max(np.abs(mf2)))
        conv.append((float(np.max(np.abs(base[k]["m_force"] - mf2))) / peak,
                     float(np.max(np.abs(base[k]["m_curv"] - mf2))) / peak,
                     float(np.max(np.abs(fine[k]["m_curv"] - mf2))) / peak,
                     abs(math.sqrt(base[k]["omega2"] / fine[k]["omega2"]) - 1)))
    chk(all(c[0] < 1e-3 and c[0] < 0.1 * c[1] for c in conv),
        "mesh split in two (70 s): the written force-method moment changes by %s of the peak; "
        "EI Y_h'' differs from it by %s (mesh x1 / x2); frequencies change %s" % (
            ", ".join("%.1e" % c[0] for c in conv),
            ", ".join("%.2f / %.2f %%" % (100 * c[1], 100 * c[2]) for c in conv),
            ", ".join("%.1e" % c[3] for c in conv)))
    b70 = by_t[70.0]
    info = []
    for k, mode in enumerate(b70["bending_modes"]):
        mm_ = np.abs(mode["bending_moment"]["moment_nm"])
        info.append("mode %d %.4g N m/m at %.2f m" % (k + 1, mm_.max(),
                                                     mode["bending_moment"]["stations_m"][int(np.argmax(mm_))]))
    m3 = modes_on_mesh(beam.nodes, d70["segs"], d70["pts"], 3, base[0]["mx"])[2]
    info.append("(mode 3, not in the catalog: %.3f Hz, %.4g N m/m at %.2f m)"
                % (math.sqrt(m3["omega2"]) / (2 * math.pi), np.max(np.abs(m3["m_force"])),
                   m3["mx"][int(np.argmax(np.abs(m3["m_force"])))]))
    print("  [info] 70 s peak |M_i| per metre of eta_i: " + "; ".join(info))
    print("self-check: %s" % ("all passed" if chk.failed == 0 else "%d FAILED" % chk.failed))
    return chk.failed


def report(doc, diags, traj):
    print("k (U = k hdot / sin theta) = %.5f; cubic h(t) residuals at Table II: %s m"
          % (traj.k, ", ".join("%.1f" % r for r in traj.residuals)))
    print("%5s %7s %6s %7s %7s %7s %6s %6s %6s %6s %6s %6s %6s"
          % ("t", "h", "M", "U", "q", "mass", "f1", "f2", "fs1", "fs2", "cg", "cgdst", "ax"))
    for b, d in zip(doc["bands"], diags):
        print("%5.0f %7.0f %6.3f %7.1f %7.0f %7.0f %6.3f %6.3f %6.3f %6.3f %6.2f %6.2f %6.2f"
              % (b["flight_time_s"], b["altitude_m"], b["mach"], b["velocity_mps"],
                 b["dynamic_pressure_pa"], b["mass_kg"] / 1e3,
                 b["bending_modes"][0]["frequency_hz"], b["bending_modes"][1]["frequency_hz"],
                 b["slosh_modes"][0]["frequency_hz"], b["slosh_modes"][1]["frequency_hz"],
                 b["cg_station_m"], d["cg_dist"], b["axial_acceleration_mps2"]))
    print("%5s %9s %9s %8s %8s %8s %8s %8s %8s %8s"
          % ("t", "T1", "T2", "I_dist", "I_sheet", "mS1", "xS1", "mS2", "xS2", "thrustMN"))
    for b, d in zip(doc["bands"], diags):
        sl = b["slosh_modes"]
        print("%5.0f %9.4g %9.4g %8.3g %8.3g %8.4g %8.2f %8.4g %8.2f %8.3f"
              % (b["flight_time_s"], b["bending_modes"][0]["generalized_mass_kg"],
                 b["bending_modes"][1]["generalized_mass_kg"], d["i_dist"], b["pitch_inertia_kgm2"],
                 sl[0]["mass_kg"], sl[0]["station_m"], sl[1]["mass_kg"], sl[1]["station_m"],
                 b["thrust_n"] / 1e6))


def body_integrals(x_g):
    """CR-326 rigid-body aerodynamic integrals over the body, lambda = 2R/D0:
    F_k = int lambda lambda' (x - x_g)^k dx, J_k = int lambda^2 (x - x_g)^k dx."""
    d0 = 2.0 * BODY_RADII[-1]
    f = [0.0, 0.0, 0.0]
    j = [0.0, 0.0, 0.0]
    for i in range(len(BODY_STATIONS) - 1):
        a, b = BODY_STATIONS[i], BODY_STATIONS[i + 1]
        ra, rb = BODY_RADII[i], BODY_RADII[i + 1]
        xs = 0.5 * (a + b) + 0.5 * (b - a) * GAUSS_X
        ws = 0.5 * (b - a) * GAUSS_W
        lam = 2.0 * (ra + (rb - ra) * (xs - a) / (b - a)) / d0
        dlam = 2.0 * (rb - ra) / (b - a) / d0
        for k in range(3):
            f[k] += float(np.sum(ws * lam * dlam * (xs - x_g) ** k))
            j[k] += float(np.sum(ws * lam ** 2 * (xs - x_g) ** k))
    return f, j, d0


def rigid_control_roots(band, with_slosh=True):
    """Roots of CR-326 App. I eqs. (I-11, 12, 15-19) without the bending modes.

    Coordinates y0, phi, [xi1, xi2], beta_C, N, P (quasi-steady slender-body
    aerodynamics, engine mass and compliance zero).  A documentation aid: the
    C++ model with bending must show these roots nearly unchanged.
    """
    u, q = band["velocity_mps"], band["dynamic_pressure_pa"]
    m, icg, xg = band["mass_kg"], band["pitch_inertia_kgm2"], band["cg_station_m"]
    fth, xe, g = band["thrust_n"], band["gimbal_station_m"], band["gravity_mps2"]
    sw = band["swivel_thrust_fraction"]
    c = band["control"]
    a0, a1, b0, ab, xv = c["a0"], c["a1_s"], c["b0"], c["abar"], c["flow_sensor_station_m"]
    (f0, f1, f2), (j0, j1, j2), d0 = body_integrals(xg)
    qq = math.pi / 2.0 * d0 ** 2 * q
    sl = band["slosh_modes"] if with_slosh else []
    ns = len(sl)
    n = 2 + ns + 3
    iy, ip, ib, i_n, i_p = 0, 1, 2 + ns, 3 + ns, 4 + ns
    mm = np.zeros((n, n))
    cc = np.zeros((n, n))
    kk = np.zeros((n, n))
    # translation (I-11)
    mm[iy, iy] = m + qq * j0 / u ** 2
    mm[iy, ip] = -qq * j1 / u ** 2
    cc[iy, iy] = 2 * qq * f0 / u
    cc[iy, ip] = -2 * qq / u * (f1 + j0)
    kk[iy, ip] = -(fth + 2 * qq * f0)
    kk[iy, ib] = -sw * fth
    # rotation (I-12)
    mm[ip, iy] = -qq * j1 / u ** 2
    mm[ip, ip] = icg + qq * j2 / u ** 2
    cc[ip, iy] = -2 * qq * f1 / u
    cc[ip, ip] = 2 * qq / u * (j1 + f2)
    kk[ip, ip] = 2 * qq * f1
    kk[ip, ib] = sw * (xe - xg) * fth
    for k, s_ in enumerate(sl):
        ik = 2 + k
        ms, xs_, ws = s_["mass_kg"], s_["station_m"], 2 * math.pi * s_["frequency_hz"]
        mm[iy, ik] = ms
        mm[ip, ik] = -ms * (xs_ - xg)
        kk[ip, ik] = -ms * g
        # slosh (I-15, 16)
        mm[ik, iy] = 1.0
        mm[ik, ip] = -(xs_ - xg)
        mm[ik, ik] = 1.0
        cc[ik, ik] = 2.0 * s_["damping_ratio"] * ws
        kk[ik, ip] = -g
        kk[ik, ik] = ws ** 2
    # control (I-17..19)
    mm[ib, i_p] = ab[6]
    cc[ib, iy] = b0 / u
    cc[ib, ip] = -(a1 + b0 * (xv - xg) / u)
    cc[ib, ib] = ab[1]
    cc[ib, i_n] = ab[3]
    cc[ib, i_p] = ab[5]
    kk[ib, ip] = -(a0 + b0)
    kk[ib, ib] = ab[0]
    kk[ib, i_n] = ab[2]
    kk[ib, i_p] = ab[4]
    mm[i_n, ib] = -1.0
    kk[i_n, i_n] = 1.0
    mm[i_p, i_n] = -1.0
    kk[i_p, i_p] = 1.0
    # first-order form: [q, qdot]; M qdd + C qd + K q = 0
    minv = np.linalg.inv(mm)
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-minv @ kk, -minv @ cc]])
    roots = np.linalg.eigvals(a)
    return sorted(roots, key=lambda z: (abs(z), z.imag))


def markdown_tables(doc, diags, traj):
    """The tables of docs/catalog/saturn-c5-like.md, printed from the model itself."""
    bands = doc["bands"]
    print("| t (s) | h (m) | pitch (deg) | dh/dt (m/s) | M | U (m/s) | q (Pa) | rho (kg/m^3) "
          "| a (m/s) | F (MN) | C_A | drag (kN) | a_x (m/s^2) |")
    print("|---" * 13 + "|")
    for b, d in zip(bands, diags):
        print("| %g | %.1f | %.2f | %.1f | %.6g | %.2f | %.0f | %.5f | %.2f | %.3f | %.3f | %.0f | %.3f |"
              % (d["t"], b["altitude_m"], d["pitch_deg"], d["hdot"], b["mach"], b["velocity_mps"],
                 b["dynamic_pressure_pa"], b["density_kgpm3"], b["speed_of_sound_mps"], b["thrust_n"] / 1e6,
                 axial_force_coefficient(b["mach"]), d["drag"] / 1e3, b["axial_acceleration_mps2"]))
    print()
    print("| t (s) | mass (t) | x_cg sheet (m) | x_cg model (m) | I sheet (kg m^2) | I model (kg m^2) "
          "| LOX (t) | RP-1 (t) | f1 (Hz) | T1 (kg) | f2 (Hz) | T2 (kg) | Y1(0) | Y2(0) |")
    print("|---" * 14 + "|")
    for b, d in zip(bands, diags):
        m1, m2 = b["bending_modes"]
        print("| %g | %.1f | %.2f | %.2f | %.3g | %.3g | %.0f | %.0f | %.3f | %.4g | %.3f | %.4g | %.2f | %.2f |"
              % (d["t"], b["mass_kg"] / 1e3, b["cg_station_m"], d["cg_dist"], b["pitch_inertia_kgm2"],
                 d["i_dist"], d["info"]["lox_kg"] / 1e3, d["info"]["rp1_kg"] / 1e3,
                 m1["frequency_hz"], m1["generalized_mass_kg"], m2["frequency_hz"], m2["generalized_mass_kg"],
                 m1["shape"]["deflections"][0], m2["shape"]["deflections"][0]))
    print()
    print("| t (s) | tank | liquid (t) | depth h (m) | surface x (m) | m_S (t, %) | x_S (m) | f_S (Hz) "
          "| pendulum L (m) |")
    print("|---" * 9 + "|")
    for b, d in zip(bands, diags):
        for name, tk in (("A RP-1", d["info"]["tank_a"]), ("B LOX", d["info"]["tank_b"])):
            print("| %g | %s | %.1f | %.3f | %.2f | %.1f (%.0f %%) | %.2f | %.4f | %.2f |"
                  % (d["t"], name, (tk["mass_kg"] + tk["fixed_mass_kg"]) / 1e3, tk["depth_m"],
                     tk["x_surface_m"], tk["mass_kg"] / 1e3, 100 * tk["fraction"], tk["station_m"],
                     tk["frequency_hz"], tk["pendulum_length_m"]))
    print()
    scale = diags[0]["info"]["scale"]
    print("Non-S-IC-propellant items, masses before the common factor %.6f that makes the t = 0 total "
          "2,899,008 kg:" % scale)
    print()
    print("| item | mass (kg) | x from (m) | x to (m) | basis |")
    print("|---|---|---|---|---|")
    for (n, m, x0, x1, src) in STRUCTURE_ITEMS:
        print("| %s | %.0f | %.2f | %.2f | %s |" % (n, m, x0, x1, src))
    print()
    print("| EI segment x (m) | EI (N m^2, after the %.2f knock-down) |" % STIFFNESS_FACTOR)
    print("|---|---|")
    for (x0, x1, r0, r1, t, e) in EI_SEGMENTS:
        if r0 is None:
            ei0 = ei1 = t * STIFFNESS_FACTOR
        else:
            ei0, ei1 = shell_ei(r0, t, e) * STIFFNESS_FACTOR, shell_ei(r1, t, e) * STIFFNESS_FACTOR
        print("| %.2f-%.2f | %s |" % (x0, x1, ("%.3g" % ei0) if ei0 == ei1 else ("%.3g to %.3g" % (ei0, ei1))))
    print()
    print("Roots of eqs. (I-11, 12, 15-19) without bending (rad/s; pairs as wn, zeta):")
    for b in bands:
        out = []
        for z in rigid_control_roots(b):
            if z.imag < -1e-9:
                continue
            if abs(z.imag) <= 1e-9:
                out.append("%.4g" % z.real)
            else:
                out.append("(%.4g, %.3f)" % (abs(z), -z.real / abs(z)))
        print("  %g s: %s" % (b["flight_time_s"], "; ".join(out)))
    print()
    print("Bending moment per metre of modal deflection at the gimbal (force method): peak |M_i| (N m/m) "
          "and its station (m)")
    print()
    print("| t (s) | mode 1 peak | at (m) | mode 2 peak | at (m) |")
    print("|---|---|---|---|---|")
    for b in bands:
        row = []
        for mode in b["bending_modes"]:
            mm_ = np.abs(mode["bending_moment"]["moment_nm"])
            row.append("%.4g | %.2f" % (mm_.max(), mode["bending_moment"]["stations_m"][int(np.argmax(mm_))]))
        print("| %g | %s |" % (b["flight_time_s"], " | ".join(row)))
    print()
    b70 = bands[4]
    print("| station | x (m) | source | Y1 | M1 (N m/m) | Y2 | M2 (N m/m) |  (70 s)")
    print("|---|---|---|---|---|---|---|")
    for st in doc["stations"]:
        cells = []
        for mode in b70["bending_modes"]:
            y = float(np.interp(st["station_m"], mode["shape"]["stations_m"], mode["shape"]["deflections"]))
            k = mode["bending_moment"]["stations_m"].index(st["station_m"])
            cells.append("%.4f | %.4g" % (y, mode["bending_moment"]["moment_nm"][k]))
        print("| `%s` | %.4f | %s | %s |" % (st["name"], st["station_m"], st["source"], " | ".join(cells)))
    d70 = diags[4]
    m3 = modes_on_mesh(Beam(mesh_nodes()).nodes, d70["segs"], d70["pts"], 3, d70["modes"][0]["mx"])
    for k, md in enumerate(m3):
        mm_ = np.abs(md["m_force"])
        print("70 s mode %d (%s): f %.4f Hz, peak |M| %.4g N m/m at %.2f m, M(x) at the stations: %s" % (
            k + 1, "catalog" if k < 2 else "not in the catalog", math.sqrt(md["omega2"]) / (2 * math.pi),
            mm_.max(), md["mx"][int(np.argmax(mm_))],
            ", ".join("%.4g" % md["m_force"][md["mx"].index(st["station_m"])] for st in doc["stations"])))
    xg70 = bands[4]["cg_station_m"]
    f_, j_, _ = body_integrals(xg70)
    print("70-s integrals (x_g = %.2f m): F0 %.6g, F1 %.6g, F2 %.6g, J0 %.6g, J1 %.6g, J2 %.6g; "
          "x_cp = x_g + F1/F0 = %.2f m" % ((xg70,) + tuple(f_) + tuple(j_) + (xg70 + f_[1] / f_[0],)))
    print("abar (ascending powers of s): " + ", ".join("%.6g" % c for c in control_polynomial()))
    print("trajectory cubic (t - 70 s), descending: " + ", ".join("%.8g" % c for c in traj.coef))
    print("k = %.6f" % traj.k)


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.normpath(os.path.join(here, "..", ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(repo, "api", "catalog", "vehicles", "saturn-c5-like.json"))
    ap.add_argument("--quiet", action="store_true", help="print only failures and the summary")
    ap.add_argument("--no-check", action="store_true", help="skip the self-check")
    ap.add_argument("--check", action="store_true",
                    help="do not write: exit 1 if the file at --out differs from what would be generated")
    ap.add_argument("--markdown", action="store_true", help="print the tables of the physics document")
    args = ap.parse_args(argv)
    doc, traj, beam, out_x, diags = build(args.quiet)
    if args.markdown:
        markdown_tables(doc, diags, traj)
        return 0
    if not args.quiet:
        report(doc, diags, traj)
    failed = 0 if args.no_check else self_check(doc, traj, beam, out_x, diags, args.quiet)
    text = to_json(doc) + "\n"
    json.loads(text)     # valid JSON
    if args.check:
        try:
            with open(args.out, encoding="utf-8") as fh:
                same = fh.read() == text
        except OSError:
            same = False
        print("%s is %s" % (args.out, "up to date" if same else "OUT OF DATE (run scripts/build-catalog)"))
        return 1 if (failed or not same) else 0
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w", encoding="utf-8") as fh:
        fh.write(text)
    print("wrote %s (%d bytes)" % (args.out, len(text)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
