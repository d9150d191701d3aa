# UH-1H 1/7-scale model rotor in forward flight, rigid blades, as the paper runs it (sec. 2.4,
# Figs. 12-14): advance ratio 0.208, disc tilted 8.85 deg forward, acoustic pressure at
# Microphone 4 (four metres ahead of the hub on the advancing side) and Microphone 5 (the same on
# the retreating side); measurements from the paper's ref. 21 (Conner & Hoad, NASA TM-84553, 1982),
# WOPWOP comparison from its ref. 22.
#
# Rotor: the model of cases/uh1h_hover.yaml (Boxwell, Yu & Schmitz, Vertica 3, 1979; Boxwell,
# Schmitz, Splettstoesser & Schultz, J. AHS 32(1), 1987): 2 blades, R = 1.045 m, chord 0.0762 m,
# NACA 0012, rectangular, untwisted, rigid (the paper validates the acoustics alone on it).
#
# Not in the paper, assumed here (replace when ref. 21 is at hand):
# - Tip Mach number 0.73, the full-scale UH-1H value (R = 24 ft, 324 rpm: 814 ft/s) that a
#   Mach-scaled model matches: Omega = 0.73 * 340.3 / 1.045 = 237.7 rad/s, V = mu Omega R =
#   51.67 m/s, advancing-tip Mach 0.882 (high-speed impulsive regime, still subsonic).
# - Controls: collective 8 deg, no cyclic. A rigid-blade run keeps its controls (no trim); the
#   real rotor teeters. The in-plane thickness pulse, which dominates at these microphones at
#   advancing-tip Mach 0.88, does not depend on them; the loading part does.
# - Microphone positions: "four metres ahead of the hub" read as 4 m upstream of the hub
#   (tunnel x = -4 m), one radius to the advancing (+y) or retreating (-y) side. Two heights each:
#   in the hub plane (where high-speed impulsive noise is measured) and 30 deg below it seen from
#   the hub (z = -4 tan 30 deg = -2.309 m, the elevation of the Boxwell/Schmitz BVI microphones).
#   Coordinates are in tunnel axes (x downstream, z up, y towards the advancing side of this
#   counter-clockwise rotor), turned into hub axes by the shaft angle.
name: uh1h_forward
description: UH-1H 1/7-scale model rotor, forward flight mu 0.208, disc 8.85 deg forward, microphones 4 m ahead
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
  omega: 237.7
  free_stream: 51.67
  # Disc tilted forward 8.85 deg: negative aft tilt (propulsive trim, the flow comes down through it)
  shaft_angle: -8.85
  density: 1.225
  speed_of_sound: 340.3
  pitch:
    collective: 8.0
discretisation:
  chordwise_panels: 10
  spanwise_panels: 24
  # 90 steps per revolution: the paper's minimum for the acoustic signal (sec. 2.4)
  azimuth_step: 4.0
wake:
  # The wake leaves the disc at about V: 1.4 m per revolution; 3 m from the hub keeps the
  # part that passes under the disc and the near wake behind it.
  prune_radius: 3.0
  # Cores of 2.5 panel sizes, with stretching: with the release floor, the per-step core limit and
  # the push-out of particles crossing a blade, the six revolutions run with the transposed
  # scheme (CT 0.003536, steady to 1e-4 over the last three); before them the case had to run
  # without stretching. Factor 1 is not checked since.
  core_size_factor: 2.5
  # The wake behind the disc merged to O(0.15^2) at the rotor: a third fewer particles, CT the
  # same to 4 digits (perf/README.md, "Wake robustness").
  merge_theta: 0.15
schedule:
  revolutions: 6
  load_ramp_revolutions: 0
acoustics:
  enabled: true
  frame: wind_tunnel
  observers:
    - {name: mic4_advancing_in_plane, kind: point, position: [-4.0, 1.045, 0.0]}
    - {name: mic5_retreating_in_plane, kind: point, position: [-4.0, -1.045, 0.0]}
    - {name: mic4_advancing_30deg_below, kind: point, position: [-4.0, 1.045, -2.309]}
    - {name: mic5_retreating_30deg_below, kind: point, position: [-4.0, -1.045, -2.309]}
