# LOLA's parameters for the walking-pattern generator (SI units: m, kg, s, rad).
# Source: the paper (Seiwald et al.) where it gives a value, otherwise an estimate for a 1.80 m,
# ~60 kg humanoid with LOLA's proportions, marked "estimate"; the MJCF model (issue 4) must agree.
format: wpg-robot 1
name: LOLA

m_t: 54.0                  # torso (RMT) mass, kg (paper)
m_F: 3.0                   # mass of each foot incl. toe, kg (paper)
g: 9.81                    # gravity, m/s^2 (paper)
Theta_t: [4.0, 3.6, 1.6]   # principal torso moments of inertia about the RMT, kg m^2 (estimate)

foot:
  L_foot: 0.276            # sole length, heel end to toe tip, m (paper)
  width: 0.16              # sole width, m (estimate)
  heel_length: 0.196       # heel segment; the toe segment is the remaining 0.080 m (estimate)
  ankle_forward: 0.07      # ankle axis ahead of the heel end, m (estimate)

# Simplified sagittal leg model of Fig. 6 (left), eqs. (1)-(3), from the toe tip upwards.
leg:
  # l1: sole to toe-joint height, l2: toe tip to toe joint, l3: toe joint to ankle (horizontal),
  # l4: ankle height above the toe joint, l5: shank, l6: thigh, l7: hip to RMT (estimates).
  l: [0.02, 0.08, 0.126, 0.08, 0.44, 0.44, 0.20]
  ankle: [-0.90, 0.60]     # ankle flexion phi_A, rad (estimate)
  knee: [0.0, 2.20]        # knee flexion phi_K, rad; 0 is the stretched knee (estimate)
  hip: [-1.50, 0.50]       # hip flexion phi_H, rad (estimate; eq. (3) needs |phi_H| < pi/2)

reach:                     # accepted foothold sequences
  step_length: 0.80        # longest horizontal travel of a swing foot, m (paper uses up to 0.7)
  step_height: 0.25        # largest height change per step, m
  min_width: 0.16          # feet at least this far apart sideways (stance-foot frame), m
  max_width: 0.45          # and at most this far, m

z_CoM: 1.03                # CoM height above the stance sole for z_t,des (Stage 3.1), m; with the home
                           # pose of lola.xml (knees bent by 0.5 rad) the three-mass CoM is at 1.038 m
z_t_safety: 0.01           # margin to z_t,min and z_t,max, m (estimate)
zmp_safety: 0.045          # support polygons shrink by this margin, m: leaves the stabiliser room (0.01 falls, see README)
