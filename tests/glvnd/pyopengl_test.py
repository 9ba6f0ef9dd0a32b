"""CTest driver: PyOpenGL (Debian's python3-opengl) draws pyopengl_sphere.py's lit GLU sphere on us and on
Mesa in the same run, on a private Xvfb; our bytes must equal llvmpipe's.

Usage: pyopengl_test.py glx|egl|osmesa glvnd|libdir|installed SWGL_LIB_DIR SWGL_GLVND_DIR SWGL_EGL_VENDOR_JSON
  glvnd:  the system's glvnd libGL.so.1 / libEGL.so.1 select our vendor library (__GLX_VENDOR_LIBRARY_NAME,
          LD_LIBRARY_PATH = the vendor's folder alone; __EGL_VENDOR_LIBRARY_FILENAMES, no LD_LIBRARY_PATH).
  libdir: LD_LIBRARY_PATH = our build/lib, whose libGL.so / libEGL.so PyOpenGL loads instead of glvnd's.
  installed: the build installed (cmake --install) into a temporary prefix, LD_LIBRARY_PATH = its lib.
"""

import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SIZE = 64


def start_xvfb():
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "640x480x24", "-nolisten",
                               "tcp"], pass_fds=[write_end], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as numbers:
        number = numbers.readline().strip()
    if not number:
        server.kill()
        sys.exit("Xvfb did not start")
    return server, ":" + number


def clean_environment(display, platform):
    environment = {key: value for key, value in os.environ.items()
                   if not key.startswith(("__GLX_", "__EGL_", "LD_LIBRARY_PATH", "LIBGL_", "GALLIUM_"))}
    environment.update({"DISPLAY": display, "PYOPENGL_PLATFORM": platform})
    return environment


def our_environment(display, platform, route, lib_dir, glvnd_dir, egl_json):
    environment = clean_environment(display, platform)
    if route == "libdir":
        environment["LD_LIBRARY_PATH"] = lib_dir
    elif platform == "glx":
        environment.update({"__GLX_VENDOR_LIBRARY_NAME": "swgl", "LD_LIBRARY_PATH": glvnd_dir})
    else:
        environment["__EGL_VENDOR_LIBRARY_FILENAMES"] = egl_json
    return environment


def mesa_environment(display, platform):
    environment = clean_environment(display, platform)
    environment.update({"__GLX_VENDOR_LIBRARY_NAME": "mesa", "LIBGL_ALWAYS_SOFTWARE": "1",
                        "GALLIUM_DRIVER": "llvmpipe"})
    return environment


def draw(platform, environment, output):
    result = subprocess.run([sys.executable, os.path.join(HERE, "pyopengl_sphere.py"), platform, output],
                            env=environment, capture_output=True, text=True, timeout=30)
    if result.returncode != 0:
        sys.exit("pyopengl_sphere.py failed (%d):\n%s%s" % (result.returncode, result.stdout, result.stderr))
    with open(output, "rb") as pixels:
        return result.stdout.strip().splitlines()[0], pixels.read()


def differing_pixels(ours, theirs):
    return sum(1 for i in range(0, len(ours), 4) if ours[i:i + 4] != theirs[i:i + 4])


def install_into(folder, lib_dir):
    prefix = os.path.join(folder, "prefix")
    subprocess.run(["cmake", "--install", os.path.dirname(lib_dir), "--prefix", prefix], check=True,
                   capture_output=True)
    return os.path.join(prefix, "lib")


def main():
    platform, route, lib_dir, glvnd_dir, egl_json = sys.argv[1:6]
    server, display = start_xvfb()
    try:
        with tempfile.TemporaryDirectory() as folder:
            if route == "installed":
                lib_dir, route = install_into(folder, lib_dir), "libdir"
            our_strings, ours = draw(platform, our_environment(display, platform, route, lib_dir, glvnd_dir,
                                                               egl_json), os.path.join(folder, "ours"))
            mesa_strings, mesa = draw(platform, mesa_environment(display, platform), os.path.join(folder, "mesa"))
    finally:
        server.terminate()
        server.wait()
    print("ours:", our_strings, "\nMesa:", mesa_strings)
    failures = []
    if not our_strings.startswith("swgl |"):
        failures.append("not drawn by swgl: " + our_strings)
    colours = len({ours[i:i + 4] for i in range(0, len(ours), 4)})
    if len(ours) != SIZE * SIZE * 4 or colours < 50:
        failures.append("no lit sphere in our image (%d bytes, %d colours)" % (len(ours), colours))
    if "llvmpipe" not in mesa_strings:
        print("Mesa did not render with llvmpipe: bytes not compared")
    elif ours != mesa:
        failures.append("%d of %d pixels differ from llvmpipe's" % (differing_pixels(ours, mesa), SIZE * SIZE))
    for failure in failures:
        print("FAIL:", failure)
    print("%d colours, %s" % (colours, "same bytes as llvmpipe" if ours == mesa else "bytes differ"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
