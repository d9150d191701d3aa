# Caradonna & Tung (1981), NASA TM-81232: two-bladed model rotor in hover, 8 deg collective, 1250 rpm
# (M_tip 0.439). Measured CT 0.00459 (validation data in cases/reference/caradonna_tung).
# Root cutout: the report's blades carry pressure stations from r/R 0.50 outward and are mounted on
# a short root fitting; the lifting surface here starts at r/R = 0.2, the usual choice of
# lifting-line and vortex-method studies of this rotor.
name: caradonna_tung_hover
description: Caradonna-Tung hover rotor, 8 deg collective, 1250 rpm
rotor:
  blades: 2
  radius: 1.143
  root_cutout: 0.2286
  precone: 0.5
  pitch_axis: 0.25
  airfoils:
    - {name: NACA0012, table: airfoils/NACA0012_paraglidyn.C81, camber_line: "0012"}
  stations:
    r: [0.2286, 1.143]
    chord: [0.1905, 0.1905]
    twist: [0.0, 0.0]
    airfoil: [NACA0012, NACA0012]
operating:
  rpm: 1250
  density: 1.225
  speed_of_sound: 340.3
  pitch:
    collective: 8.0
discretisation:
  chordwise_panels: 6
  spanwise_panels: 16
  azimuth_step: 10.0
wake:
  # Particles released from a coarse sheet need overlapping cores (twice the released panel size).
  core_size_factor: 2.0
  # Strengths relaxed towards their field's vorticity every step (Pedrizzetti), and the pitch
  # ramped up over the first revolution below: together they keep long runs of this rotor's wake
  # (perf/README.md, "Wake robustness": at 8 x 20 panels, 10 deg steps, core factor 1 the run
  # keeps CT at 0.0043-0.0046 from the 3rd to the 8th revolution and stops at 9.3, where without
  # them it stops at 4.1).
  relaxation: 0.3
schedule:
  revolutions: 3
  load_ramp_revolutions: 0
  pitch_ramp_revolutions: 1
outputs:
  vtk_every_steps: 9
