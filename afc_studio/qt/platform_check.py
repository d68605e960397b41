"""Can Qt open a window on this machine? Said in our words before Qt aborts in its own.

Qt's xcb platform (an X11 display) links a dozen system libraries that a minimal Debian lacks;
without one, Qt prints "Could not load the Qt platform plugin xcb" and aborts the process.
:func:`platform_problem` finds what is missing before the QApplication exists (``ldd`` on the
plugin itself, so a library a new Qt adds is found too) and the application says which
packages to install, and that the command line needs no display. ``make displaydeps`` runs
``python -m afc_studio.qt.platform_check --install``, which installs them as root.

This module imports no Qt binding module, only the PySide6 package's location.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import socket
import subprocess
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path

# The Debian package of each shared library Qt's xcb platform and its widgets load.
DEBIAN_PACKAGES = {
    "libxcb-cursor.so.0": "libxcb-cursor0",
    "libxcb-icccm.so.4": "libxcb-icccm4",
    "libxcb-keysyms.so.1": "libxcb-keysyms1",
    "libxcb-image.so.0": "libxcb-image0",
    "libxcb-render-util.so.0": "libxcb-render-util0",
    "libxcb-xkb.so.1": "libxcb-xkb1",
    "libxkbcommon-x11.so.0": "libxkbcommon-x11-0",
    "libxcb-shape.so.0": "libxcb-shape0",
    "libxcb-randr.so.0": "libxcb-randr0",
    "libxcb-xinerama.so.0": "libxcb-xinerama0",
    "libxcb-xfixes.so.0": "libxcb-xfixes0",
    "libxcb-sync.so.1": "libxcb-sync1",
    "libxcb-shm.so.0": "libxcb-shm0",
    "libxcb-render.so.0": "libxcb-render0",
    "libxcb-util.so.1": "libxcb-util1",
    "libxcb-glx.so.0": "libxcb-glx0",
    "libxcb-xinput.so.0": "libxcb-xinput0",
    "libxcb.so.1": "libxcb1",
    "libX11-xcb.so.1": "libx11-xcb1",
    "libX11.so.6": "libx11-6",
    "libxkbcommon.so.0": "libxkbcommon0",
    "libEGL.so.1": "libegl1",
    "libGL.so.1": "libgl1",
    "libOpenGL.so.0": "libopengl0",
    "libfontconfig.so.1": "libfontconfig1",
    "libfreetype.so.6": "libfreetype6",
    "libdbus-1.so.3": "libdbus-1-3",
    "libglib-2.0.so.0": "libglib2.0-0",
    "libgthread-2.0.so.0": "libglib2.0-0",
    "libSM.so.6": "libsm6",
    "libICE.so.6": "libice6",
}
_HEADLESS = {"offscreen", "minimal", "vnc"}


def xcb_plugin() -> Path | None:
    """The Qt xcb platform plugin of the installed PySide6, or None where there is none."""
    import importlib.util

    spec = importlib.util.find_spec("PySide6")
    if spec is None or not spec.submodule_search_locations:
        return None
    plugin = Path(next(iter(spec.submodule_search_locations))) / "Qt" / "plugins" / "platforms" / "libqxcb.so"
    return plugin if plugin.is_file() else None


def missing_libraries(plugin: Path | None = None) -> list[str]:
    """The shared libraries (sonames) the xcb plugin needs and the loader cannot find."""
    plugin = plugin or xcb_plugin()
    if plugin is None or shutil.which("ldd") is None:
        return []
    try:
        listing = subprocess.run(["ldd", str(plugin)], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError):
        return []
    return not_found(listing)


def not_found(listing: str) -> list[str]:
    """The sonames an ``ldd`` listing marks ``=> not found``, sorted, each once."""
    return sorted({m.group(1) for m in re.finditer(r"^\s*(\S+)\s+=>\s+not found", listing, re.MULTILINE)})


def debian_package(soname: str) -> str:
    """The Debian package that ships ``soname`` (a library outside the table: its usual name)."""
    known = DEBIAN_PACKAGES.get(soname)
    if known:
        return known
    match = re.fullmatch(r"lib(.+)\.so\.(\d+)", soname)
    if not match:
        return soname
    stem, major = match.groups()
    return f"lib{stem.lower()}{'-' if stem[-1].isdigit() else ''}{major}"


def platform_problem(environ: Mapping[str, str] | None = None) -> str | None:
    """Why Qt cannot open a window here, in a user's words, or None when nothing stands in the way."""
    env = os.environ if environ is None else environ
    platform = env.get("QT_QPA_PLATFORM", "").split(":")[0].strip()
    if platform in _HEADLESS or platform.startswith("wayland") or sys.platform != "linux":
        return None
    if not platform and env.get("WAYLAND_DISPLAY"):
        return None  # Qt picks its Wayland platform first there
    if not env.get("DISPLAY"):
        return ("AFC Studio's window needs a display, and none is set (DISPLAY is empty).\n"
                "Everything the window does also runs from the command line without one: "
                "see `afc-studio --help` (simulate, design, report, study, calibrate, export).")
    missing = missing_libraries()
    if not missing:
        return None
    packages = sorted({debian_package(name) for name in missing})
    return ("AFC Studio cannot start Qt's 'xcb' platform plugin (the X11 display): the system "
            f"libraries {', '.join(missing)} are missing.\n"
            f"Install them (as root): apt-get install -y {' '.join(packages)}\n"
            "(`make displaydeps` does this), or use the command line, which needs no display: "
            "`afc-studio --help`.")


def x_server_listens(display: str, timeout_s: float = 1.0) -> bool | None:
    """Does anything accept connections where ``display`` (``[host]:N[.screen]``) points: the
    local socket of display N (abstract, then /tmp/.X11-unix/XN) or TCP port 6000 + N of the
    host? None for a display string of another form. ``timeout_s`` in seconds."""
    match = re.fullmatch(r"([^:/]*):(\d+)(?:\.\d+)?", display.strip())
    if not match:
        return None
    host, number = match.group(1), int(match.group(2))
    if host not in ("", "unix"):
        try:
            socket.create_connection((host, 6000 + number), timeout=timeout_s).close()
        except OSError:
            return False
        return True
    for path in (f"\0/tmp/.X11-unix/X{number}", f"/tmp/.X11-unix/X{number}"):
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as probe:
            probe.settimeout(timeout_s)
            try:
                probe.connect(path)
            except OSError:
                continue
            return True
    return False


def explain_fatal(
    message: str, earlier: Sequence[str] = (), environ: Mapping[str, str] | None = None
) -> str | None:
    """Our explanation for Qt's fatal message about its platform plugin (None for any other),
    from what Qt said before it (``earlier``): Qt ends with the same words, and even names
    libxcb-cursor0, whether a library is missing or the X display did not answer."""
    if "platform plugin" not in message:
        return None
    env = os.environ if environ is None else environ
    if missing := missing_libraries():
        packages = " ".join(sorted({debian_package(name) for name in missing}))
        cause = (f"the system libraries {', '.join(missing)} are missing: install them as root with "
                 f"`apt-get install -y {packages}` (`make displaydeps` does this)")
    elif any("could not connect to display" in line for line in earlier):
        display = env.get("DISPLAY", "")
        # xcb's own "Authorization required" goes straight to standard error, not through Qt.
        why = {True: "an X server listens there but refused this user (its cookie, XAUTHORITY, is "
                     "missing or wrong, or the server lets no one else in)",
               False: "no X server runs there, or it cannot be reached from here",
               None: "it did not answer"}[x_server_listens(display)]
        cause = (f"it could not connect to the X display {display!r} (DISPLAY): {why}. Qt's line "
                 "about libxcb-cursor0 is not the cause: every library its xcb platform needs is installed")
    else:
        cause = ("on Linux, the X11 plugin needs libxcb-cursor0 and the other xcb libraries "
                 "(`make displaydeps` installs them)")
    return (f"AFC Studio: Qt could not start its platform plugin (message above): {cause}. "
            "The command line works without a display: `afc-studio --help`.")


def main(argv: list[str] | None = None) -> int:
    """``python -m afc_studio.qt.platform_check [--install]``: name or install what is missing."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--install", action="store_true", help="install the missing packages (as root)")
    args = parser.parse_args(argv)
    missing = missing_libraries()
    if not missing:
        print("Qt's display platform (xcb) finds every library it needs.")
        return 0
    packages = sorted({debian_package(name) for name in missing})
    if args.install and os.geteuid() == 0 and shutil.which("apt-get"):
        # Flushed: apt-get writes to the same stream, and the line belongs before its output.
        print(f"Installing what Qt's display platform lacks: {' '.join(packages)}", flush=True)
        env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
        subprocess.run(["apt-get", "update", "-qq"], check=False, env=env)
        done = subprocess.run(["apt-get", "install", "-y", "-qq", *packages], check=False, env=env)
        still = missing_libraries()
        if done.returncode == 0 and not still:
            return 0
        print(f"Still missing after apt-get: {', '.join(still) or '(apt-get failed)'}", file=sys.stderr)
        return 1
    print(f"Qt's display platform (xcb) lacks {', '.join(missing)}; install them as root with:\n"
          f"  apt-get install -y {' '.join(packages)}", file=sys.stderr)
    return 0 if not args.install else 1


if __name__ == "__main__":
    sys.exit(main())
