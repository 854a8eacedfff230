cmocka_dep = dependency('cmocka')

# Programs that link the library's objects (not libhgl.so) find the image
# I/O module here (src/io/image_io.c).
add_test_setup('hgl', env: {'HGL_IO_MODULE': io_module.full_path()}, is_default: true)

# Unit and image tests: name, sources, what they link against, suite.
# 'internal' tests see src/ and link the library's objects directly;
# 'public' tests use only the public headers' API and link libhgl.so.
unit_tests = [
  ['image_io', ['test_image_io.c'], 'internal', 'io'],
]
subdir('raster')
subdir('simd')
subdir('api')
subdir('texture')
subdir('fragment')
subdir('lighting')
subdir('pixels')
subdir('dlist')
subdir('select')
subdir('eval')
subdir('glu')
subdir('glut')
subdir('accuracy')
subdir('io')
subdir('stress')
subdir('fuzz')
subdir('build')
subdir('mesa')
subdir('bench')

foreach t : unit_tests
  deps = [cmocka_dep, m_dep, threads_dep]
  deps += t[2] == 'internal' ? [hgl_internal_dep] : [hgl_dep]
  exe = executable('test_' + t[0], t[1], dependencies: deps)
  test(t[0], exe, suite: t[3], timeout: 300)
endforeach
