# UH-1H 1/7-scale model rotor in hover: thickness noise at the in-plane microphone (rigid blades).
# Geometry: D. A. Boxwell, Y. H. Yu and F. H. Schmitz, "Hovering impulsive noise: some measured
# and calculated results", Vertica 3 (1979) 35-45 (NASA TM-78758): 2 blades, R = 1.045 m,
# chord 0.0762 m (aspect ratio 13.71), NACA 0012, rectangular untwisted blades; microphone in the
# rotor plane at 3.09 R; hover tip Mach numbers 0.85-0.95 (0.88 here). The root cutout is not
# needed to the accuracy of a thickness-noise signal, which the outer 30 % of the span dominates:
# 0.15 R is used. Loading noise needs the panel method's pressure jumps (surface source history,
# rw::acoustics::surface_emission); this job is thickness only.
# Run: rotorwake noise cases/noise/uh1h_hover_thickness.yaml --out out/uh1h_hover
medium:
  density_kg_m3: 1.225
  sound_speed_m_s: 340.3
rotor:
  blades: 2
  speed_rpm: 2736.6        # Omega R / c = 0.88
  rotation: counterclockwise
  psi0_deg: 0.0
source:
  type: rigid_blade
  radius_m: 1.045
  root_cutout_m: 0.157
  chord_m: 0.0762
  thickness_ratio: 0.12
  pitch_deg: 0.0
  pitch_axis_chord: 0.25
  chordwise_panels: 16
  spanwise_panels: 40
  steps_per_revolution: 720
frame:
  type: flight
  hub_velocity_m_s: [0.0, 0.0, 0.0]
  observers_move_with_hub: true
observers:
  - name: inplane_3R
    kind: point
    position: [3.229, 0.0, 0.0]      # 3.09 R in the rotor plane
  - name: directivity_3R
    kind: line                       # from the rotor plane to 60 deg below it, 3.09 R from the hub
    start: [3.229, 0.0, 0.0]
    end: [1.6145, 0.0, -2.7964]
    count: 7
output:
  observer_samples: 2048
  interpolation: cubic
  plots: true
