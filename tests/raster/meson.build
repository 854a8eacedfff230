# raster tests: appended to unit_tests (built by the loop in tests/meson.build).
# Expected values come from the tests' own computations (exact integer
# geometry, long double / double reference pipelines), never from hgl.
unit_tests += [
  ['raster_matrix', files('test_matrix.c'), 'internal', 'raster'],
  ['raster_matrix_api', files('test_matrix_api.c'), 'public', 'raster'],
  ['raster_setup', files('test_setup.c'), 'internal', 'raster'],
  ['raster_coverage', files('test_coverage.c'), 'public', 'raster'],
  ['raster_coverage_internal', files('test_coverage_internal.c'), 'internal', 'raster'],
  ['raster_watertight', files('test_watertight.c'), 'internal', 'raster'],
  ['raster_watertight_api', files('test_watertight_api.c'), 'public', 'raster'],
  ['raster_wzero', files('test_wzero.c'), 'public', 'raster'],
  ['raster_adversarial', files('test_adversarial.c'), 'public', 'raster'],
  ['raster_prims', files('test_prims.c'), 'public', 'raster'],
  ['raster_parallel', files('test_parallel.c'), 'internal', 'raster'],
  ['raster_hierarchy', files('test_hierarchy.c'), 'internal', 'raster'],
  ['raster_tiny', files('test_tiny.c'), 'internal', 'raster'],
]
unit_tests += [['raster_hiz', files('test_hiz.c'), 'internal', 'raster']]
unit_tests += [['raster_deferred_clear', files('test_deferred_clear.c'), 'internal', 'raster']]
