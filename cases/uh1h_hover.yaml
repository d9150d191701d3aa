# UH-1H 1/7-scale model rotor in hover (Boxwell, Schmitz, Splettstoesser & Schultz, "Helicopter
# model rotor-blade vortex interaction impulsive noise: scalability and parametric variations",
# J. AHS 32(1), 1987; and Schmitz & Boxwell hover tests): 2 blades, R = 1.045 m, chord 0.0762 m,
# NACA 0012, untwisted, rigid blades; hover tip Mach 0.88. Microphone in the rotor plane 3 m from the
# hub as in the paper's WOPWOP comparison.
name: uh1h_hover
description: UH-1H 1/7-scale model rotor, hover, M_tip 0.88, in-plane microphone at 3 m
rotor:
  blades: 2
  radius: 1.045
  root_cutout: 0.209
  airfoils:
    - {name: NACA0012, table: airfoils/NACA0012_paraglidyn.C81, camber_line: "0012"}
  stations:
    r: [0.209, 1.045]
    chord: [0.0762, 0.0762]
    twist: [0.0, 0.0]
operating:
  omega: 286.6
  density: 1.225
  speed_of_sound: 340.3
  pitch:
    collective: 4.0
discretisation:
  chordwise_panels: 10
  spanwise_panels: 24
  azimuth_step: 4.0
schedule:
  revolutions: 6
  load_ramp_revolutions: 0
acoustics:
  enabled: true
  observers:
    - {name: in_plane_3m, kind: point, position: [0.0, -3.0, 0.0]}
