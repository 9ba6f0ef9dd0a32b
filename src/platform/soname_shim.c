/* Intentionally empty: this soname exists so that programs linked against it load libswgl.so.0,
 * which holds every entry point (see the top-level CMakeLists.txt). */
typedef int swgl_soname_shim_translation_unit_is_not_empty;
