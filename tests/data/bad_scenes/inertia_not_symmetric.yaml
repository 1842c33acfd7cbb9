# Intentional error: a full inertia matrix that is not symmetric.
# expect: tests/data/bad_scenes/inertia_not_symmetric.yaml:4: field 'airframe.inertia_kg_m2': must be symmetric
airframe:
  inertia_kg_m2: [[3.65e-3, 1.0e-4, 0], [0, 3.68e-3, 0], [0, 0, 7.03e-3]]
