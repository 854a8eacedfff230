# Public-API tests: each links libhgl.so and sees only the public headers.
# Expected values are computed by the tests from the GL 1.1 specification
# (and OSMesa's documented behaviour), never taken from hgl's output.
unit_tests += [
  ['api_errors', files('test_errors.c'), 'public', 'api'],
  ['api_state', files('test_state.c'), 'public', 'api'],
  ['api_readpixels', files('test_readpixels.c'), 'public', 'api'],
  ['api_osmesa', files('test_osmesa.c'), 'public', 'api'],
  ['api_prims', files('test_prims.c'), 'public', 'api'],
  ['api_depth', files('test_depth.c'), 'public', 'api'],
  ['api_image', files('test_image.c'), 'public', 'api'],
]
unit_tests += [['api_interleaved', files('test_interleaved.c'), 'public', 'api']]
unit_tests += [['api_index', files('test_index.c'), 'public', 'api']]
unit_tests += [['api_buffers', files('test_buffers.c'), 'public', 'api']]
unit_tests += [['api_elements', files('test_elements.c'), 'public', 'api']]
unit_tests += [['api_parallel_arrays', files('test_parallel_arrays.c'), 'public', 'api']]
unit_tests += [['api_plain_arrays', files('test_plain_arrays.c'), 'public', 'api']]
unit_tests += [['api_clear', files('test_clear.c'), 'public', 'api']]
