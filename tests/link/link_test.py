#!/usr/bin/env python3
"""CTest: programs are built against swgl the ways users build them, and run on it.

    link_test.py exports BUILD                 each soname exports its list, libswgl.so.0 defines them all
    link_test.py build-tree BUILD SOURCE WAY   cc prog.c -I SOURCE/include -L BUILD/lib -l... (WAY below)
    link_test.py install BUILD SOURCE          cmake --install into a temporary prefix, then consumers
                                               through cc, pkg-config, find_package(swgl) and
                                               find_package(OpenGL), swgl-run
    link_test.py deb BUILD SOURCE              cpack -G DEB: the package's file list

X programs run on a private Xvfb. Each run checks that swgl rendered (GL_RENDERER and the pixels) and
that the libraries the loader took are ours (ldd).
"""
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
PROGRAMS = os.path.join(HERE, "programs")
RENDERER = "renderer: swgl"
# WAY: (program, libraries, needs X)
WAYS = {
    "osmesa": ("osmesa_clear.c", ["-lOSMesa"], False),
    "gl": ("glx_clear.c", ["-lGL", "-lX11"], True),
    "glut": ("glut_clear.c", ["-lGL", "-lGLU", "-lglut"], True),
    "opengl_glx": ("glx_clear.c", ["-lOpenGL", "-lGLX", "-lX11"], True),
    "egl": ("egl_clear.c", ["-lEGL"], True),
}
# A program that finds OSMesa with dlopen at run time, as PyOpenGL and many plugins do.
DLOPEN_OSMESA = """
import ctypes
osmesa = ctypes.CDLL("libOSMesa.so.8")
osmesa.OSMesaCreateContextExt.restype = ctypes.c_void_p
osmesa.OSMesaGetCurrentContext.restype = ctypes.c_void_p
osmesa.glGetString.restype = ctypes.c_char_p
context = osmesa.OSMesaCreateContextExt(0x1908, 16, 0, 0, None)
pixels = ctypes.create_string_buffer(16 * 16 * 4)
osmesa.OSMesaMakeCurrent(ctypes.c_void_p(context), pixels, 0x1401, 16, 16)
print(osmesa.glGetString(0x1F00).decode())
"""
SONAMES = ["libOSMesa.so.8", "libGL.so.1", "libOpenGL.so.0", "libGLX.so.0", "libEGL.so.1"]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)
    return condition


def run(command, **kwargs):
    result = subprocess.run(command, capture_output=True, text=True, timeout=300, **kwargs)
    if result.returncode != 0:
        print("$ " + " ".join(command) + "\n" + result.stdout + result.stderr)
    return result


class Xvfb:
    def __enter__(self):
        read_end, write_end = os.pipe()
        self.server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "640x480x24",
                                        "-nolisten", "tcp"], pass_fds=[write_end],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        with os.fdopen(read_end) as numbers:
            self.display = ":" + numbers.readline().strip()
        return self

    def __exit__(self, *exception):
        self.server.terminate()
        self.server.wait()


def clean_environment(**extra):
    environment = {k: v for k, v in os.environ.items()
                   if not k.startswith(("LD_", "__GLX_", "__EGL_", "MESA_", "LIBGL_", "PKG_CONFIG"))}
    environment.update(extra)
    return environment


def run_on_swgl(executable, lib_dir, environment, display=None):
    """Runs it, checks swgl rendered and that ldd resolves every GL soname it needs into lib_dir."""
    if display:
        environment = dict(environment, DISPLAY=display)
    result = run([executable], env=environment)
    name = os.path.basename(executable)
    check(result.returncode == 0, f"{name} exited {result.returncode}: {result.stdout}{result.stderr}")
    check(RENDERER in result.stdout, f"{name} did not render on swgl: {result.stdout}")
    loaded = run(["ldd", executable], env=environment).stdout
    for line in loaded.splitlines():
        fields = line.split()
        if fields and fields[0] in SONAMES + ["libswgl.so.0"]:
            where = fields[2] if len(fields) > 2 else "?"
            check(os.path.realpath(where).startswith(os.path.realpath(lib_dir)),
                  f"{name}: {fields[0]} resolves to {where}, not into {lib_dir}")


def test_exports(build):
    lib_dir = os.path.join(build, "lib")
    core = defined_functions(os.path.join(lib_dir, "libswgl.so.0"))
    source = os.path.join(HERE, "..", "..", "src", "platform", "sonames")
    for soname in SONAMES:
        with open(os.path.join(source, soname + ".symbols")) as listing:
            expected = set(line.strip() for line in listing if line.strip() and not line.startswith("#"))
        exported = defined_functions(os.path.join(lib_dir, soname))
        check(exported == expected, f"{soname} exports {len(exported)} functions, its list has "
              f"{len(expected)}: missing {sorted(expected - exported)[:5]}, extra {sorted(exported - expected)[:5]}")
        check(expected <= core, f"libswgl.so.0 lacks {sorted(expected - core)[:5]} of {soname}'s list")
        dynamic = run(["readelf", "-d", os.path.join(lib_dir, soname)]).stdout
        check("Filter library: [libswgl.so.0]" in dynamic, f"{soname} is no filter of libswgl.so.0")


def defined_functions(path):
    listing = run(["nm", "-D", "--defined-only", path]).stdout
    return set(f[2] for f in (line.split() for line in listing.splitlines())
               if len(f) == 3 and f[1] in "TWi" and not f[2].startswith("_"))


def build_and_run(way, compile_flags, lib_dir, work, environment):
    program, libraries, needs_x = WAYS[way]
    executable = os.path.join(work, way)
    compiled = run(["cc", os.path.join(PROGRAMS, program), "-o", executable] + compile_flags + libraries)
    if not check(compiled.returncode == 0, f"{way}: does not build: {compiled.stderr}"):
        return
    if needs_x:
        with Xvfb() as server:
            run_on_swgl(executable, lib_dir, environment, server.display)
    else:
        run_on_swgl(executable, lib_dir, environment)


def test_build_tree(build, source, way):
    lib_dir = os.path.join(build, "lib")
    with tempfile.TemporaryDirectory(prefix="swgl-link-") as work:
        build_and_run(way, ["-I" + os.path.join(source, "include"), "-L" + lib_dir], lib_dir, work,
                      clean_environment(LD_LIBRARY_PATH=lib_dir))


def check_relocatable(tree, build, installed_prefix):
    """`tree` is an install moved away from `installed_prefix`: its libraries' RUNPATHs are relative to
    themselves, and no text file names the build folder or the prefix it was installed to."""
    for folder, _, files in os.walk(tree):
        for file_name in files:
            path = os.path.join(folder, file_name)
            if ".so" in file_name and not os.path.islink(path):
                dynamic = run(["readelf", "-d", path]).stdout
                runpaths = [line for line in dynamic.splitlines() if "RUNPATH" in line or "RPATH" in line]
                check(all("$ORIGIN" in line and build not in line for line in runpaths),
                      f"{path}: RUNPATH is not relative to itself: {runpaths}")
            elif file_name.endswith((".pc", ".cmake")) or file_name == "swgl-run":
                with open(path) as text:
                    contents = text.read()
                check(build not in contents and installed_prefix not in contents,
                      f"{path} names the build folder or the prefix it was installed to")


def test_install(build, source):
    with tempfile.TemporaryDirectory(prefix="swgl-install-") as work:
        prefix = os.path.join(work, "prefix")
        installed = run(["cmake", "--install", build, "--prefix", prefix])
        if not check(installed.returncode == 0, "cmake --install failed"):
            return
        # Moved after installing: nothing may name the prefix it was installed to (the EGL vendor file
        # must: glvnd wants an absolute library_path, so it is left out of the check).
        moved = os.path.join(work, "moved")
        shutil.move(prefix, moved)
        check_relocatable(moved, build, prefix)
        lib_dir = os.path.join(moved, "lib")
        environment = clean_environment(LD_LIBRARY_PATH=lib_dir)
        for way in WAYS:
            build_and_run(way, ["-I" + os.path.join(moved, "include"), "-L" + lib_dir], lib_dir, work, environment)
        check_pkg_config(moved, lib_dir, work, environment)
        check_cmake_consumer(moved, lib_dir, work, environment)
        check_swgl_run(moved, work)


def check_pkg_config(prefix, lib_dir, work, environment):
    pkg_environment = clean_environment(PKG_CONFIG_PATH=os.path.join(lib_dir, "pkgconfig"))
    for package in ["gl", "opengl", "glx", "egl", "osmesa"]:
        check(run(["pkg-config", "--exists", package], env=pkg_environment).returncode == 0,
              f"pkg-config does not know {package}")
    flags = run(["pkg-config", "--cflags", "--libs", "osmesa", "gl"], env=pkg_environment).stdout.split()
    check(any(f.startswith("-L") and os.path.realpath(f[2:]) == os.path.realpath(lib_dir) for f in flags),
          f"pkg-config --libs osmesa gl does not point into the prefix: {flags}")
    executable = os.path.join(work, "osmesa_pkg_config")
    compiled = run(["cc", os.path.join(PROGRAMS, "osmesa_clear.c"), "-o", executable] + flags)
    if check(compiled.returncode == 0, f"pkg-config build failed: {compiled.stderr}"):
        run_on_swgl(executable, lib_dir, environment)


def check_cmake_consumer(prefix, lib_dir, work, environment):
    consumer_build = os.path.join(work, "consumer")
    configured = run(["cmake", "-S", os.path.join(HERE, "consumer"), "-B", consumer_build,
                      "-DCMAKE_PREFIX_PATH=" + prefix], env=clean_environment())
    built = run(["cmake", "--build", consumer_build], env=clean_environment())
    if not check(configured.returncode == 0 and built.returncode == 0, "the CMake consumer does not build"):
        return
    with open(os.path.join(consumer_build, "found_libraries.txt")) as found:
        for line in found.read().splitlines():
            check(os.path.realpath(line.split("=", 1)[1]).startswith(os.path.realpath(prefix)),
                  f"find_package(OpenGL) found the system's, not swgl's: {line}")
    run_on_swgl(os.path.join(consumer_build, "osmesa_clear"), lib_dir, environment)
    with Xvfb() as server:
        run_on_swgl(os.path.join(consumer_build, "glx_clear"), lib_dir, environment, server.display)


def check_swgl_run(prefix, work):
    swgl_run = os.path.join(prefix, "bin", "swgl-run")
    info = run([swgl_run, "--info"], env=clean_environment())
    check(info.returncode == 0 and "GL_RENDERER      swgl" in info.stdout and
          os.path.join(prefix, "lib", "libswgl.so.0") in os.path.normpath(info.stdout).replace("/bin/..", ""),
          f"swgl-run --info: {info.stdout}{info.stderr}")
    missing = run([swgl_run, os.path.join(work, "no-such-program")], env=clean_environment())
    check(missing.returncode == 127 and "no such program" in missing.stderr,
          f"swgl-run of a missing program: exit {missing.returncode}, {missing.stderr}")
    # Programs that know nothing of swgl: linked against the system's libOSMesa.so.8 (Mesa), libGL.so.1
    # (glvnd: glxinfo), libEGL.so.1 (eglinfo), and one that dlopens libOSMesa.so.8 (ctypes).
    system_osmesa = os.path.join(work, "osmesa_system")
    if run(["cc", os.path.join(PROGRAMS, "osmesa_clear.c"), "-o", system_osmesa, "-lOSMesa"]).returncode == 0:
        linked = run([swgl_run, system_osmesa], env=clean_environment())
        check(RENDERER in linked.stdout, f"swgl-run of a program linked against Mesa's OSMesa: {linked.stdout}")
    dlopened = run([swgl_run, sys.executable, "-c", DLOPEN_OSMESA], env=clean_environment())
    check(dlopened.stdout.startswith("swgl"), f"swgl-run of a program that dlopens OSMesa: {dlopened.stdout}"
          f"{dlopened.stderr}")
    with Xvfb() as server:
        glxinfo = run([swgl_run, "glxinfo", "-B"], env=clean_environment(DISPLAY=server.display))
        check("OpenGL renderer string: swgl" in glxinfo.stdout, f"swgl-run glxinfo -B: {glxinfo.stdout}")
        eglinfo = run([swgl_run, "eglinfo"], env=clean_environment(DISPLAY=server.display))
        check("EGL vendor string: swgl" in eglinfo.stdout, f"swgl-run eglinfo: {eglinfo.stdout}")


def test_deb(build, source):
    with tempfile.TemporaryDirectory(prefix="swgl-deb-") as work:
        made = run(["cpack", "-G", "DEB", "-B", work], cwd=build)
        packages = [f for f in os.listdir(work) if f.endswith(".deb")]
        if not check(made.returncode == 0 and len(packages) == 1, f"cpack made {packages}"):
            return
        listing = run(["dpkg-deb", "-c", os.path.join(work, packages[0])]).stdout
        files = sorted(line.split()[5].lstrip(".") for line in listing.splitlines()
                       if not line.startswith("d"))
        check_deb_layout(files)


def check_deb_layout(files):
    triplet = run(["gcc", "-print-multiarch"]).stdout.strip()
    multiarch = f"/usr/lib/{triplet}"
    expected = {f"{multiarch}/swgl/{name}" for name in SONAMES + ["libswgl.so.0"]}
    expected |= {f"{multiarch}/swgl/{name.split('.so')[0]}.so" for name in SONAMES}
    expected |= {f"{multiarch}/swgl/pkgconfig/{pc}.pc" for pc in ["gl", "opengl", "glx", "egl", "osmesa"]}
    expected |= {f"{multiarch}/swgl/cmake/swgl/swglConfig.cmake", f"{multiarch}/swgl/cmake/swgl/swglConfigVersion.cmake",
                 f"{multiarch}/libGLX_swgl.so.0", f"{multiarch}/libEGL_swgl.so.0",
                 "/usr/share/glvnd/egl_vendor.d/50_swgl.json", "/usr/bin/swgl-run", "/usr/libexec/swgl/swgl-probe"}
    expected |= {f"/usr/include/swgl/GL/{h}" for h in ["gl.h", "glext.h", "glx.h", "osmesa.h"]}
    present = set(files)
    check(expected <= present, f"the package lacks {sorted(expected - present)}")
    check(present <= expected | {f"{multiarch}/swgl/libswgl.so"},
          f"the package holds unexpected files {sorted(present - expected)}")


def main():
    command, build = sys.argv[1], os.path.abspath(sys.argv[2])
    if command == "exports":
        test_exports(build)
    elif command == "build-tree":
        test_build_tree(build, sys.argv[3], sys.argv[4])
    elif command == "install":
        test_install(build, sys.argv[3])
    elif command == "deb":
        test_deb(build, sys.argv[3])
    print(f"{len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
