# Intentional error: a planar section in a multirotor scene.
# expect: tests/data/bad_scenes/planar_without_model.yaml:3: field 'planar': is only read with 'model: planar'
planar:
  mass_kg: 0.5
