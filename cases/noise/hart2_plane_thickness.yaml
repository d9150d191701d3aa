# HART II baseline rotor (40 % Mach-scaled BO 105) in the DNW wind tunnel: thickness noise on the
# microphone plane 2.215 m below the hub (13 x 17 points), rigid blades. Rotor data from the
# reference data's README (HART II): 4 blades, R = 2.0 m, chord 0.121 m, root cutout 0.22 R,
# Omega = 109.12 rad/s (1042 rpm), V = 32.9 m/s, rho = 1.2055 kg/m^3, c = 341.7 m/s, geometric
# shaft angle 5.3 deg aft. Section NACA 23012: its thickness distribution is the NACA 4-digit one
# used here (camber and the trailing-edge tab do not move fluid and are left out); twist and
# precone are left out of this thickness-only job. Loading noise needs the coupled solution's
# pressure jumps (surface source history).
# Axes: hub axes (z along the shaft). The tunnel stream and the horizontal microphone plane are
# rotated into them by the 5.3 deg shaft tilt: U = 32.9 (cos 5.3, 0, sin 5.3) m/s; plane centre
# 2.215 (sin 5.3, 0, -cos 5.3) m, first axis along the tunnel (cos 5.3, 0, sin 5.3). Microphone
# spacing 0.5 m (17 points streamwise over 8 m, 13 across over 6 m).
# Run: rotorwake noise cases/noise/hart2_plane_thickness.yaml --out out/hart2_plane
medium:
  density_kg_m3: 1.2055
  sound_speed_m_s: 341.7
rotor:
  blades: 4
  speed_rpm: 1042.03      # 109.12 rad/s
  rotation: counterclockwise
  psi0_deg: 0.0           # blade 0 over the tail (+x, downstream) at t = 0
source:
  type: rigid_blade
  radius_m: 2.0
  root_cutout_m: 0.44
  chord_m: 0.121
  thickness_ratio: 0.12
  pitch_deg: 0.0
  pitch_axis_chord: 0.25
  chordwise_panels: 10
  spanwise_panels: 30
  steps_per_revolution: 360
frame:
  type: wind_tunnel
  free_stream_m_s: [32.759, 0.0, 3.039]
observers:
  # Hub axes (the shaft is tilted 5.3 deg aft): the level tunnel plane 2.215 m below the hub,
  # x -4 ... 4 m along the stream and y -3 ... 3 m, 17 x 13 microphones.
  - name: plane_2215
    kind: grid
    origin: [-3.77830, -3.0, -2.57498]
    edge_u: [7.96580, 0.0, 0.73896]
    edge_v: [0.0, 6.0, 0.0]
    count_u: 17
    count_v: 13
  - name: transverse_line_2m_downstream
    kind: line                  # 11 microphones across the stream, 2 m behind the hub
    start: [2.0, -2.5, -2.215]
    end: [2.0, 2.5, -2.215]
    count: 11
output:
  observer_samples: 512
  interpolation: cubic
  plots: true
