# The ANOPP2 comparison rotor (CROTOR propeller of the reference data, 2 blades, Rtip 1.1684 m) at
# 2200 rpm climbing at 5 m/s along +z, compact-line loads from CCBlade (converted by
# scripts/convert_anopp2_loads.py). Observers carried with the hub at 30.48 m: in the rotor plane
# and 45 deg behind it (the reference's const_vel cases), and a directivity sphere.
# Run: rotorwake noise cases/noise/anopp2_rotor_2200rpm.yaml --out out/anopp2_2200rpm
medium:
  density_kg_m3: 1.226
  sound_speed_m_s: 340.0
rotor:
  blades: 2
  speed_rpm: 2200.0
  rotation: counterclockwise
  psi0_deg: 90.0            # blade 1 along +y at t = 0
source:
  type: compact_line
  file: ../reference/anopp2/ccblade_omega11_compact_line.csv
  steps_per_revolution: 720
frame:
  type: flight
  hub_velocity_m_s: [0.0, 0.0, 5.0]
  observers_move_with_hub: true
observers:
  # the two ANOPP2 microphones, in the rotor plane and 45 deg behind it, as a 2-point line
  - name: anopp2_observers
    kind: line
    start: [30.48, 0.0, 0.0]
    end: [21.55261, 0.0, -21.55261]
    count: 2
  - name: directivity_sphere
    kind: sphere
    centre: [0.0, 0.0, 0.0]
    radius: 30.48
    count_polar: 19
    count_azimuth: 8
output:
  observer_samples: 2048
  interpolation: cubic
  plots: false
