# Whole-library checks: exported symbols, and a user's build against the
# installed headers and library.
python3 = find_program('python3')
public_headers = files('../../include/GL/gl.h', '../../include/GL/osmesa.h',
  '../../include/hgl/hgl.h')
fs = import('fs')
foreach h : ['GL/glu.h', 'GL/glut.h', 'hgl/present.h']
  if fs.exists('../../include/' + h)
    public_headers += files('../../include/' + h)
  endif
endforeach
test('exports', python3,
  args: [files('test_exports.py'), libhgl.get_shared_lib()] + public_headers,
  suite: 'build')
test('prefetches', python3, args: [files('test_prefetches.py'), libhgl.get_shared_lib()],
  suite: 'build')
# In a sanitized build the installed library is instrumented, so the user's
# program must be built with the same sanitizers.
san = get_option('b_sanitize')
user_cflags = san == 'none' ? '' : '-fsanitize=' + san
test('install', find_program('sh'),
  args: [files('test_install.sh'), meson.project_build_root(), meson.project_source_root(),
    user_cflags],
  depends: [libhgl.get_shared_lib(), libhgl.get_static_lib(), io_module],
  suite: 'build', is_parallel: false, timeout: 300)
