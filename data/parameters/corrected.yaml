# Cooperrider bogie: the report's Table 2.1 and the constants of its code listing (model.cc),
# with the shear modulus corrected to the report text: G = 2.1e11/(2(1+0.27)) = 8.27e10 Pa.
# One source of truth: the reference model and the multibody model both read this file.
# Keys carry their SI unit. Per-axle-box values: the equations multiply k1, k2, k3 by 2 (two boxes
# per wheelset) and k4, k5, D1, D2 by 2 (two secondary suspension sides).
name: corrected
description: >-
  As 'report' but with the shear modulus of the report text, G = 2.1e11/(2(1+0.27)) = 8.27e10 Pa
  (the listing's 1.0224e11 comes from a mistyped Poisson's ratio, +23.7 % creep stiffness).
k1_N_per_m: 1823000.0        # primary lateral stiffness, per axle box
k2_N_per_m: 3646000.0        # primary longitudinal stiffness, per axle box, at +-d1
k3_N_per_m: 3646000.0        # primary vertical stiffness, per axle box, at +-d1
k4_N_per_m: 182300.0         # secondary lateral stiffness, per side
k5_N_per_m: 333300.0         # secondary vertical stiffness, per side, at +-d2
k6_N_m_per_rad: 2710000.0    # secondary yaw stiffness frame/car body
D1_N_s_per_m: 20000.0        # secondary vertical damper, per side, at +-d2
D2_N_s_per_m: 29200.0        # secondary lateral damper, per side
D6_N_m_s_per_rad: 500000.0   # secondary yaw damper (listing constant D6 = 500e3)
a_m: 0.75                    # half the lateral distance between the nominal contact points
b_m: 1.074                   # half the wheelbase
d1_m: 0.62                   # half the lateral spacing of the primary springs
d2_m: 0.68                   # half the lateral spacing of the secondary springs
h1_m: 0.0762                 # primary suspension below the frame centre of mass
h2_m: 0.6584                 # frame centre of mass below the secondary suspension
h3_m: 0.8654                 # secondary suspension below the car body roll centre
h4_m: 0.034600000000000075   # car body centre of mass above its roll centre: listing h4 = 0.9 - h3
m_w_kg: 1022.0               # wheelset mass
m_f_kg: 2918.9               # bogie frame mass
m_c_kg: 44388.0              # car body mass (the model carries half a car: m_c/4 per wheelset)
I_wx_kg_m2: 678.0
I_wy_kg_m2: 80.0
I_wz_kg_m2: 678.0
I_fx_kg_m2: 6780.0
I_fy_kg_m2: 6780.0
I_fz_kg_m2: 6780.0
I_cx_kg_m2: 280000.0
r0_m: 0.425                  # nominal rolling radius
g_m_per_s2: 9.82             # listing's gravity
mu: 0.15                     # wheel/rail friction coefficient
G_Pa: 82677165354.3307       # E/(2(1+nu)) with E = 2.1e11 Pa, nu = 0.27 (the report text, 8.27e10)
E_Pa: 2.1e11                 # Young's modulus of wheel and rail steel (bogie table make: Hertz)
nu: 0.27                     # Poisson's ratio (bogie table make: Hertz, Kalker's coefficients)
c_contact_N_s_per_m: 0        # viscous vertical contact damping per wheel: none in the report
