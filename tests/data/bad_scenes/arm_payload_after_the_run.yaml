# Intentional error: a payload picked up after the run has ended.
# expect: tests/data/bad_scenes/arm_payload_after_the_run.yaml:13: field 'arm.payload.pickup_s': 5 s is outside the run
simulation:
  duration_s: 3
arm:
  links:
    - name: shoulder
      mass_kg: 0.1
      inertia_kg_m2: [1.0e-5, 3.4e-4, 3.4e-4]
      offset_m: [0.2, 0, 0]
  payload:
    mass_kg: 0.15
    pickup_s: 5
