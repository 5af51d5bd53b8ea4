# DYTSI's full car (CooperriderOrthogonalModel of the public repository daniele-bigoni/dytsi,
# D. Bigoni, DTU, LGPL-3): a car body on two Cooperrider bogies. The geometry, stiffnesses and
# dampings are those of its input file inputBifurcation-Cooperrider-straight.xml (the same in all
# three of its input files; ../shared/reference/dytsi/), the masses, inertias, mu, g and G those its
# model code hard-codes. Read by models/full-car.urdf; every element is explained in
# docs/full-car.md. Keys carry their SI unit; the DYTSI name is the key's first part.
# Frames (DYTSI's): x forward, y left, z up; every point below is relative to a body's centre of
# mass. Per-element values: each bogie has 2 of each secondary element, each wheelset 2 of each
# primary element (left and right).
name: dytsi-full-car
description: >-
  DYTSI CooperriderOrthogonalModel: car body and two Cooperrider bogies (input file
  inputBifurcation-Cooperrider-straight.xml and the constants of its model code, G as coded
  2.1e11/(2(1-0.27))).
# geometry [m]
r0_m: 0.425      # nominal wheel radius: wheelset centre height above the rails
h1_m: 0.0762     # frame centre of mass above the axle
h2_m: 1.5584     # car body centre of mass above the frame centre of mass
a_m: 0.75        # lateral position of the primary lateral spring on the wheelset
l1_m: 0.3        # lateral length of the primary lateral spring
l2_m: 0.3        # primary lateral spring (frame end) to secondary lateral spring (frame end)
l3_m: 0.3        # lateral length of the secondary lateral spring
v1_m: 0.6488     # primary vertical spring seat on the frame, above its centre of mass
v2_m: 0.3        # secondary vertical spring seat on the frame, above the primary seat
v3_m: 0.3        # secondary vertical spring length (read by DYTSI, unused: h2 - v4 - v1 - v2)
v4_m: 0.3096     # secondary vertical spring seat on the car body, below its centre of mass
u1_m: 7.5        # half the distance between the bogie centres
u2_m: 1.074      # half the wheelbase
x1_m: 0.349      # frame end of the primary longitudinal spring, from the frame centre
s1_m: 0.62       # lateral half-spacing of the primary vertical and longitudinal springs
s2_m: 0.6584     # secondary lateral spring above the frame centre of mass
s3_m: 0.68       # lateral half-spacing of the secondary vertical springs and dampers
s4_m: 0.759      # longitudinal length of the secondary longitudinal (yaw) spring and damper
# stiffness [N/m] and damping [N s/m], per element
k1_N_per_m: 1823000.0   # primary lateral
k2_N_per_m: 3646000.0   # primary longitudinal
k3_N_per_m: 3646000.0   # primary vertical (preloaded)
k4_N_per_m: 182300.0    # secondary lateral
k5_N_per_m: 333300.0    # secondary vertical (preloaded)
k6_N_per_m: 903350.0    # secondary longitudinal, at y = +-(a + l1 + l2 + l3/2) = +-1.5 m: the yaw stiffness
D1_N_s_per_m: 20000.0   # secondary vertical
D2_N_s_per_m: 29200.0   # secondary lateral
D3_N_s_per_m: 0.0       # primary longitudinal
D4_N_s_per_m: 0.0       # primary vertical
D5_N_s_per_m: 0.0       # primary lateral
D6_N_s_per_m: 166669.0  # secondary longitudinal: the yaw damper
# masses [kg] and inertias about the centre of mass [kg m^2], as DYTSI's model code hard-codes
m_c_kg: 44388.0
I_cx_kg_m2: 280000.0
I_cy_kg_m2: 500000.0    # DYTSI's pitch equation divides by I_cx instead (docs/full-car.md)
I_cz_kg_m2: 500000.0
m_f_kg: 2918.9
I_fx_kg_m2: 6780.0
I_fy_kg_m2: 6780.0
I_fz_kg_m2: 6780.0
m_w_kg: 1022.0
I_wx_kg_m2: 678.0
I_wy_kg_m2: 80.0
I_wz_kg_m2: 678.0
# contact and gravity
g_m_per_s2: 9.81
mu: 0.15
G_Pa: 143835616438.35617  # as coded: 2.1e11/(2(1-0.27)); E/(2(1+nu)) would be 8.27e10 Pa
E_Pa: 2.1e11              # for bogie table make (Hertz); the table used is DYTSI's own
nu: 0.27
c_contact_N_s_per_m: 0    # viscous vertical contact damping per wheel: none
