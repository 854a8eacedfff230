project('hgl', ['c', 'cpp'],
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>=1.0.0',
  default_options: [
    'c_std=c11',
    'cpp_std=c++17',
    'warning_level=2',
    'buildtype=debugoptimized',
    'b_ndebug=if-release',
  ])

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')

# -ffp-contract=off is part of the rasterizer's correctness argument: shared
# edges are evaluated with expressions that must round identically in every
# triangle (src/raster/raster.h).  It is required, not tuning.
common_args = ['-ffp-contract=off', '-fvisibility=hidden']
warning_args = cc.get_supported_arguments([
  '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes', '-Wvla', '-Wpointer-arith',
  '-Wformat=2', '-Wundef', '-Wno-unused-parameter', '-Wdouble-promotion=0',
  '-Wimplicit-fallthrough',
])
add_project_arguments(common_args + warning_args + ['-D_POSIX_C_SOURCE=200809L'], language: 'c')
add_project_arguments(common_args + ['-fvisibility-inlines-hidden'], language: 'cpp')

m_dep = cc.find_library('m', required: false)
threads_dep = dependency('threads')
oiio_dep = dependency('OpenImageIO')
dl_dep = dependency('dl')

inc_public = include_directories('include')
inc_src = include_directories('src')

subdir('src')

hgl_dep = declare_dependency(link_with: libhgl.get_shared_lib(), include_directories: inc_public)
# Tests of internals link the objects directly and see src/.
hgl_internal_dep = declare_dependency(link_with: hgl_core,
  include_directories: [inc_public, inc_src], dependencies: [m_dep, threads_dep, dl_dep])

subdir('demos')
if get_option('tests')
  subdir('tests')
endif
