# rotorwake resolved case: every default filled in. SI units, angles in degrees;
# units are given after each value.
name: "hart2_baseline"
description: "HART II baseline, BO105 40% model, 6 deg descent, mu 0.151"
rotor:
  blades: 4
  radius: 2  # m
  root_cutout: 0.44  # m
  rotation: counterclockwise  # one of counterclockwise, clockwise
  precone: 2.5  # deg
  pitch_axis: 0.25  # chord fraction
  aerodynamic_centre: 0.25  # chord fraction
  hinge_offset: 0.44  # m
  unsteady_pitching_moment: lattice  # one of lattice, theodorsen, none
  airfoils:
    - name: "NACA23012mod"
      table: "cases/airfoils/NACA23012_HART2.C81"
      camber_line: "23012"
      thickness_ratio: 0.12
      trailing_edge_tab: 0  # deg
  stations:
    r: [0.44, 2]  # m
    chord: [0.121, 0.121]  # m
    twist: [4.24, -2]  # deg
    sweep: [0, 0]  # m
    airfoil: ["NACA23012mod", "NACA23012mod"]
  structure:
    r: [0.44, 2]  # m
    mass_per_length: [0.948, 0.948]  # kg/m
    i11: [0.000623, 0.000623]  # kg m^2/m
    i22: [8.89e-06, 8.89e-06]  # kg m^2/m
    i33: [0.00061, 0.00061]  # kg m^2/m
    ea: [1640000, 1640000]  # N
    gj: [250, 250]  # N m^2
    ei_flap: [190, 190]  # N m^2
    ei_lag: [4710, 4710]  # N m^2
    cg_offset: [0, 0]  # m
    tension_offset: [0, 0]  # m
    lag_damping_ratio: 0.02  # fraction of critical, 0 <= zeta < 1
    torsion_damping_ratio: 0.02  # fraction of critical, 0 <= zeta < 1
operating:
  omega: 109.12  # rad/s
  free_stream: 32.9  # m/s
  shaft_angle: 4.3  # deg
  flight_path_angle: -6  # deg
  density: 1.2055  # kg/m^3
  speed_of_sound: 341.7  # m/s
  kinematic_viscosity: 1.46e-05  # m^2/s
  pitch:
    collective: 3.347465889  # deg
    cyclic_cos: 1.278512378  # deg
    cyclic_sin: -0.495710279  # deg
    higher_harmonics: []
discretisation:
  chordwise_panels: 10
  spanwise_panels: 30
  chordwise_spacing: cosine  # one of uniform, cosine, tip, root_and_tip
  spanwise_spacing: root_and_tip  # one of uniform, cosine, tip, root_and_tip
  azimuth_step: 4  # deg
  beam_elements: 20
  load_extrapolation: none  # one of none, linear
wake:
  kernel: winckelmans_leonard  # one of winckelmans_leonard, gaussian
  stretching: transposed  # one of transposed, classical, none
  integrator: rk2  # one of rk2, rk3
  diffusion: none  # one of none, core_spreading
  core_size_factor: 2.5
  near_wake_length: 0.25
  max_shed_particles_per_edge: 1
  step_limited_cores: true
  max_stretch: 1000
  push_out_crossings: true
  merge_theta: 0.15
  relaxation: 0.3
  relaxation_every_steps: 1
  prune_age: 0  # s
  prune_radius: 12  # m
  prune_min_strength: 0  # m^3/s
schedule:
  revolutions: 18  # rev
  load_ramp_revolutions: 3  # rev
  pitch_ramp_revolutions: 0  # rev
  wake_start_revolution: 13  # rev
  early_wake: prescribed  # one of free, prescribed
  early_wake_inflow: uniform  # one of uniform, drees
  periodicity_tolerance: 0.01
  checkpoint_every_revolutions: 1
acoustics:
  enabled: true
  frame: wind_tunnel  # one of wind_tunnel, flight
  samples_per_revolution: 1024
  observers:
    - name: "plane"
      kind: grid  # one of point, line, grid, sphere
      origin: [-4, -2.69, -2.215]  # m
      edge_u: [8, 0, 0]  # m
      edge_v: [0, 5.39, 0]  # m
      count_u: 17
      count_v: 13
    - name: "array"
      kind: line  # one of point, line, grid, sphere
      start: [2, -2.5, -2.215]  # m
      end: [2, 2.5, -2.215]  # m
      count: 11
outputs:
  vtk_every_steps: 0
  loads_every_steps: 1
  plots: true
elastic: true
