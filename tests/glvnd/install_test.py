"""CTest: `cmake --install BUILD --prefix TMP` installs the glvnd vendor files as glvnd expects them.

Checks the installed libGLX_swgl.so.0 / libEGL_swgl.so.0 (soname, RUNPATH relative to themselves, never a
build path) and share/glvnd/egl_vendor.d/50_swgl.json (library_path = the installed library). Where the
install also holds libswgl.so.0 (the top-level install rules), glxinfo -B and eglinfo then run on the
installed vendor libraries through the system's glvnd, on a private Xvfb, and must report swgl.

Usage: install_test.py BUILD_DIR VENDOR_DIR LIB_DIR  (the last two relative to the prefix, as configured)
"""

import json
import os
import subprocess
import sys
import tempfile

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def dynamic_section(path):
    return subprocess.run(["readelf", "-d", path], capture_output=True, text=True, check=True).stdout


def check_vendor_library(path, build_dir, vendor_dir, lib_dir):
    check(os.path.isfile(path), path + " not installed")
    if not os.path.isfile(path):
        return
    section = dynamic_section(path)
    check("[" + os.path.basename(path) + "]" in section, path + ": soname is not its file name")
    relative = os.path.relpath(lib_dir, vendor_dir)
    expected = "$ORIGIN" if relative == "." else "$ORIGIN/" + relative
    runpath = [line.split("[", 1)[1].rstrip("]") for line in section.splitlines() if "(RUNPATH)" in line]
    # One RUNPATH serves both install layouts (cmake/install_layout.cmake): this one's entry must be in it.
    check(runpath and expected in runpath[0].split(":"), path + ": RUNPATH has no " + expected + "\n" + section)
    check(build_dir not in section, path + " names the build folder")


def start_xvfb():
    read_end, write_end = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", "640x480x24", "-nolisten",
                               "tcp"], pass_fds=[write_end], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as numbers:
        return server, ":" + numbers.readline().strip()


def run_installed(prefix, vendor_dir, json_path):
    server, display = start_xvfb()
    base = {key: value for key, value in os.environ.items() if not key.startswith(("__GLX_", "__EGL_", "LD_"))}
    base["DISPLAY"] = display
    try:
        glx = subprocess.run(["glxinfo", "-B"], capture_output=True, text=True, timeout=20,
                             env=dict(base, __GLX_VENDOR_LIBRARY_NAME="swgl",
                                      LD_LIBRARY_PATH=os.path.join(prefix, vendor_dir)))
        egl = subprocess.run(["eglinfo"], capture_output=True, text=True, timeout=20,
                             env=dict(base, __EGL_VENDOR_LIBRARY_FILENAMES=json_path))
    finally:
        server.terminate()
        server.wait()
    check("OpenGL renderer string: swgl" in glx.stdout, "installed GLX vendor: glxinfo -B\n" + glx.stdout + glx.stderr)
    check("EGL vendor string: swgl" in egl.stdout, "installed EGL vendor: eglinfo\n" + egl.stdout[:2000] + egl.stderr)
    print("installed vendors ran: glxinfo -B and eglinfo report swgl")


def main():
    build_dir, vendor_dir, lib_dir = sys.argv[1:4]
    with tempfile.TemporaryDirectory() as prefix:
        subprocess.run(["cmake", "--install", build_dir, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)
        vendors = os.path.join(prefix, vendor_dir)
        for name in ("libGLX_swgl.so.0", "libEGL_swgl.so.0"):
            check_vendor_library(os.path.join(vendors, name), build_dir, vendor_dir, lib_dir)
        json_path = os.path.join(prefix, "share/glvnd/egl_vendor.d/50_swgl.json")
        with open(json_path) as vendor_file:
            vendor = json.load(vendor_file)
        check(vendor.get("file_format_version") == "1.0.0", "vendor file format is not 1.0.0")
        check(vendor.get("ICD", {}).get("library_path") == os.path.join(vendors, "libEGL_swgl.so.0"),
              "library_path is not the installed library: " + str(vendor))
        if os.path.isfile(os.path.join(prefix, lib_dir, "libswgl.so.0")):
            run_installed(prefix, vendor_dir, json_path)
        else:
            print("libswgl.so.0 is not installed (no install rule for the core yet): programs not run")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
