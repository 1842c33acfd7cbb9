# Intentional error: a negative principal moment.
# expect: tests/data/bad_scenes/inertia_not_pd.yaml:4: field 'airframe.inertia_kg_m2': is not positive definite
airframe:
  inertia_kg_m2: [3.65e-3, -3.68e-3, 7.03e-3]
