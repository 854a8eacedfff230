procs_c = custom_target('procs',
  input: files('../include/GL/gl.h', '../include/GL/osmesa.h', '../include/hgl/hgl.h'),
  output: 'procs_table.c',
  command: [find_program('python3'), files('../scripts/gen_procs.py'), '@OUTPUT@', '@INPUT@'])

core_sources = files(
  'context.c',
  'math/matrix.c',
  'fb/framebuffer.c',
  'prim/assemble.c',
  'raster/kern_avx2.c',
  'raster/kern_c.c',
  'raster/kern_sse2.c',
  'raster/line.c',
  'raster/pool.c',
  'raster/setup.c',
  'raster/smooth.c',
  'raster/simd.c',
  'raster/tri.c',
  'fragment/texture.c',
  'vertex/light.c',
  'vertex/transform.c',
  'api/accum.c',
  'api/arrays.c',
  'api/attrib.c',
  'api/dlist.c',
  'api/draw.c',
  'api/eval.c',
  'api/fog.c',
  'api/fragops.c',
  'api/get.c',
  'api/image.c',
  'api/light.c',
  'api/matrix.c',
  'api/osmesa.c',
  'api/pixelmap.c',
  'api/pixels.c',
  'api/polygon.c',
  'api/procs.c',
  'api/rasterpos.c',
  'api/select.c',
  'api/readpix.c',
  'api/state.c',
  'api/texenv.c',
  'api/texture.c',
  'api/vertex.c',
  'io/image_io.c',
)

# GLU and GLUT subsets and the window presenter (each folder lists its
# sources in a variable of its own).
glu_sources = []
glut_sources = []
glut_deps = []
subdir('glu')
subdir('glut')

module_dir = get_option('prefix') / get_option('libdir') / 'hgl'
hgl_core = static_library('hgl_core', core_sources, glu_sources, glut_sources, procs_c,
  include_directories: [inc_public, inc_src],
  c_args: ['-DHGL_MODULE_DIR="' + module_dir + '"'],
  dependencies: [m_dep, threads_dep, dl_dep] + glut_deps,
  pic: true)

# Picture files through OpenImageIO, in a module of their own that
# io/image_io.c loads at the first use (so that programs which never read
# or write a file do not load OpenImageIO and its ~260 libraries).
io_module = shared_module('hgl-io', 'io/image_io.cpp',
  include_directories: [inc_src],
  dependencies: [oiio_dep],
  install: true,
  install_dir: module_dir)

version_script = meson.current_source_dir() / 'hgl.map'
libhgl = both_libraries('hgl',
  link_whole: hgl_core,
  dependencies: [m_dep, threads_dep, dl_dep] + glut_deps,
  link_args: cc.get_supported_link_arguments('-Wl,--version-script=' + version_script),
  link_depends: files('hgl.map'),
  version: meson.project_version(),
  install: true)

install_headers('../include/GL/gl.h', '../include/GL/osmesa.h', subdir: 'hgl/GL')
foreach h : ['glu.h', 'glut.h']
  if import('fs').exists('../include/GL/' + h)
    install_headers('../include/GL/' + h, subdir: 'hgl/GL')
  endif
endforeach
install_headers('../include/hgl/hgl.h', '../include/hgl/present.h', subdir: 'hgl/hgl')

pkg = import('pkgconfig')
pkg.generate(libhgl,
  name: 'hgl',
  description: 'Software OpenGL 1.x with OSMesa-compatible off-screen contexts',
  subdirs: 'hgl')
