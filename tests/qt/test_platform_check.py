"""Can Qt open a window here (afc_studio.qt.platform_check), and does the set-up install exactly
the lock: ``ldd``'s listing read, sonames named as Debian packages, the messages a user reads
without libraries or without a display, and the Makefile and lock file checked against
pyproject.toml."""

from __future__ import annotations

import importlib.metadata
import os
import re
import socket
import stat
import subprocess
import sys
import tomllib
from collections.abc import Callable
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

from afc_studio.qt import platform_check
from afc_studio.qt.app import run_gui

ROOT = Path(__file__).resolve().parents[2]

# ldd on PySide6 6.12's libqxcb.so in a fresh Debian 12 minbase chroot with only python3,
# python3-venv, make, git, xvfb and xauth installed, and make sysdeps' offscreen libraries
# (captured there, verbatim: the loader lists a library missing twice, once per library needing it).
FRESH_DEBIAN_LDD = (Path(__file__).parent / "data" / "ldd-libqxcb-fresh-debian12.txt").read_text()
FRESH_DEBIAN_MISSING = [
    "libxcb-cursor.so.0", "libxcb-icccm.so.4", "libxcb-image.so.0", "libxcb-keysyms.so.1",
    "libxcb-render-util.so.0", "libxcb-render.so.0", "libxcb-shape.so.0", "libxcb-util.so.1",
    "libxcb-xkb.so.1", "libxkbcommon-x11.so.0",
]
FRESH_DEBIAN_PACKAGES = (
    "libxcb-cursor0 libxcb-icccm4 libxcb-image0 libxcb-keysyms1 libxcb-render-util0 libxcb-render0 "
    "libxcb-shape0 libxcb-util1 libxcb-xkb1 libxkbcommon-x11-0"
)


def _fake_tools(folder: Path, ldd_listing: str, after_install: str | None = None) -> Path:
    """A PATH folder with an ``ldd`` printing ``ldd_listing`` and an ``apt-get`` that records its
    arguments and, on ``install``, makes ldd print ``after_install`` from then on."""
    folder.mkdir()
    (folder / "listing").write_text(ldd_listing)
    (folder / "after").write_text(after_install if after_install is not None else ldd_listing)
    scripts = {
        "ldd": f'#!/bin/sh\n/bin/cat "{folder}/listing"\n',
        "apt-get": (f'#!/bin/sh\necho "$@" >> "{folder}/apt.log"\n'
                    f'[ "$1" = install ] && /bin/cp "{folder}/after" "{folder}/listing"\nexit 0\n'),
    }
    for name, text in scripts.items():
        (folder / name).write_text(text)
        (folder / name).chmod(stat.S_IRWXU)
    return folder


@pytest.fixture
def fresh_debian(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """This machine as a fresh Debian sees it: ldd (and apt-get, harmless) are the fakes above."""
    tools = _fake_tools(tmp_path / "bin", FRESH_DEBIAN_LDD, after_install=FRESH_DEBIAN_LDD.replace(
        "=> not found", "=> /lib/x86_64-linux-gnu/installed.so (0x00007f2c1c000000)"))
    monkeypatch.setenv("PATH", str(tools))
    plugin = tmp_path / "libqxcb.so"
    plugin.write_bytes(b"\x7fELF")
    monkeypatch.setattr(platform_check, "xcb_plugin", lambda: plugin)
    return tools


def test_ldd_listing_gives_each_missing_soname_once_sorted() -> None:
    assert platform_check.not_found(FRESH_DEBIAN_LDD) == FRESH_DEBIAN_MISSING
    assert platform_check.not_found("\tlibc.so.6 => /lib/x86_64-linux-gnu/libc.so.6 (0x1)\n") == []


def test_missing_libraries_runs_ldd_on_the_plugin(fresh_debian: Path) -> None:
    assert platform_check.missing_libraries() == FRESH_DEBIAN_MISSING


def test_sonames_name_their_debian_packages() -> None:
    # The issue's list (Debian 12's package of each soname), and the usual rule for one outside it.
    expected = {
        "libxcb-cursor.so.0": "libxcb-cursor0", "libxcb-icccm.so.4": "libxcb-icccm4",
        "libxcb-keysyms.so.1": "libxcb-keysyms1", "libxcb-image.so.0": "libxcb-image0",
        "libxcb-render-util.so.0": "libxcb-render-util0", "libxcb-xkb.so.1": "libxcb-xkb1",
        "libxkbcommon-x11.so.0": "libxkbcommon-x11-0", "libxcb-shape.so.0": "libxcb-shape0",
        "libxcb-randr.so.0": "libxcb-randr0", "libxcb-xinerama.so.0": "libxcb-xinerama0",
        "libX11-xcb.so.1": "libx11-xcb1", "libgthread-2.0.so.0": "libglib2.0-0",
        "libxcb-present.so.0": "libxcb-present0", "libfoo2.so.3": "libfoo2-3",
        "ld-linux-x86-64.so.2": "ld-linux-x86-64.so.2",
    }
    assert {soname: platform_check.debian_package(soname) for soname in expected} == expected


def test_missing_libraries_message_names_them_and_their_packages(fresh_debian: Path) -> None:
    problem = platform_check.platform_problem({"DISPLAY": ":99"})
    assert problem == (
        "AFC Studio cannot start Qt's 'xcb' platform plugin (the X11 display): the system "
        f"libraries {', '.join(FRESH_DEBIAN_MISSING)} are missing.\n"
        f"Install them (as root): apt-get install -y {FRESH_DEBIAN_PACKAGES}\n"
        "(`make displaydeps` does this), or use the command line, which needs no display: "
        "`afc-studio --help`."
    )


def test_no_display_says_so_and_points_at_the_command_line(fresh_debian: Path) -> None:
    problem = platform_check.platform_problem({})
    assert problem is not None
    assert problem.startswith("AFC Studio's window needs a display, and none is set (DISPLAY is empty).")
    assert "runs from the command line without one: see `afc-studio --help`" in problem


@pytest.mark.parametrize("environ", [
    {"QT_QPA_PLATFORM": "offscreen"}, {"QT_QPA_PLATFORM": "wayland"}, {"WAYLAND_DISPLAY": "wayland-0"},
])
def test_platforms_without_x11_are_not_checked(fresh_debian: Path, environ: dict[str, str]) -> None:
    assert platform_check.platform_problem(environ) is None


def test_a_display_with_every_library_has_no_problem(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    tools = _fake_tools(tmp_path / "bin", FRESH_DEBIAN_LDD.replace("=> not found", "=> /lib/x.so (0x1)"))
    monkeypatch.setenv("PATH", str(tools))
    monkeypatch.setattr(platform_check, "xcb_plugin", lambda: tmp_path)
    assert platform_check.platform_problem({"DISPLAY": ":0"}) is None


def test_the_window_is_not_attempted_without_a_display(
    fresh_debian: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    for name in ("QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"):
        monkeypatch.delenv(name, raising=False)
    assert run_gui(None) == 1
    assert capsys.readouterr().err.startswith("AFC Studio's window needs a display")


def test_displaydeps_names_the_packages_to_a_user(
    fresh_debian: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    assert platform_check.main(["--install"]) == 1
    assert capsys.readouterr().err == (
        f"Qt's display platform (xcb) lacks {', '.join(FRESH_DEBIAN_MISSING)}; install them as root with:\n"
        f"  apt-get install -y {FRESH_DEBIAN_PACKAGES}\n"
    )
    assert not (fresh_debian / "apt.log").exists()


def test_displaydeps_installs_the_packages_as_root(
    fresh_debian: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(os, "geteuid", lambda: 0)
    assert platform_check.main(["--install"]) == 0
    assert (fresh_debian / "apt.log").read_text().splitlines() == [
        "update -qq", f"install -y -qq {FRESH_DEBIAN_PACKAGES}"]
    assert platform_check.missing_libraries() == []
    assert platform_check.main([]) == 0
    assert capsys.readouterr().out.endswith("Qt's display platform (xcb) finds every library it needs.\n")


# The Makefile and the lock file.

def _make_variables(makefile: str) -> dict[str, str]:
    assignments = re.finditer(r"^(\w+)\s*:?=\s*(.*)$", makefile, re.MULTILINE)
    return {m.group(1): m.group(2).strip() for m in assignments}


def _recipe(makefile: str, target: str) -> list[str]:
    match = re.search(rf"^{re.escape(target)}:.*\n((?:\t.*\n)+)", makefile, re.MULTILINE)
    assert match, f"Makefile has no recipe for {target}"
    return [line.strip() for line in match.group(1).splitlines()]


def test_make_setup_installs_the_lock_hash_checked_and_resolves_nothing() -> None:
    makefile = (ROOT / "Makefile").read_text()
    assert re.search(r"^setup: \$\(VENV\)/\.stamp-installed$", makefile, re.MULTILINE)
    assert _make_variables(makefile)["LOCK"] == "requirements/lock.txt"
    pip = [line for line in _recipe(makefile, "$(VENV)/.stamp-installed") if " install " in line]
    assert pip == [
        "$(BIN)/pip install -q --require-hashes --no-deps -r $(LOCK)",
        "$(BIN)/pip install -q --no-deps --no-build-isolation -e .",
    ]


def _locked() -> dict[str, str]:
    """Each package of requirements/lock.txt (normalised name) and its pinned version."""
    text = (ROOT / "requirements" / "lock.txt").read_text()
    pins = re.findall(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==(\S+) \\\n((?:\s+--hash=sha256:[0-9a-f]{64}.*\n)+)",
                      text, re.MULTILINE)
    entries = re.findall(r"^[A-Za-z0-9]", text, re.MULTILINE)
    assert len(pins) == len(entries), "every entry of the lock is an exact version with its hashes"
    return {canonicalize_name(name): version for name, version, _ in pins}


def _pyproject_requirements() -> list[Requirement]:
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())
    named = [*data["project"]["dependencies"], *data["build-system"]["requires"]]
    for extra in data["project"]["optional-dependencies"].values():
        named += extra
    return [Requirement(text) for text in named]


def test_the_lock_pins_every_dependency_pyproject_names_within_its_bounds() -> None:
    locked = _locked()
    requirements = _pyproject_requirements()
    assert {"numpy", "pyside6", "pytest", "mypy", "pyinstaller", "hatchling"} <= {
        canonicalize_name(r.name) for r in requirements}
    outside = {r.name: locked.get(canonicalize_name(r.name)) for r in requirements
               if locked.get(canonicalize_name(r.name)) not in r.specifier}
    assert outside == {}, "lock.txt lacks these or pins them outside pyproject.toml's bounds"


def test_the_lock_covers_the_extras_pyproject_asks_of_its_dependencies() -> None:
    # dask[distributed]: what dask's own metadata lists for that extra is locked too.
    locked = _locked()
    asked = [(r.name, extra) for r in _pyproject_requirements() for extra in r.extras]
    assert ("dask", "distributed") in asked
    lacking = []
    for name, extra in asked:
        for text in importlib.metadata.requires(name) or []:
            requirement = Requirement(text)
            if requirement.marker and requirement.marker.evaluate({"extra": extra}) \
                    and canonicalize_name(requirement.name) not in locked:
                lacking.append(f"{name}[{extra}] needs {requirement.name}")
    assert lacking == []


# Qt's own fatal message, and what it said before it, on a display it cannot open.

QT_FATAL = ("This application failed to start because no Qt platform plugin could be initialized. "
            "Reinstalling the application may fix this problem.")
QT_BEFORE = [
    "From 6.5.0, xcb-cursor0 or libxcb-cursor0 is needed to load the Qt xcb platform plugin.",
    'Could not load the Qt platform plugin "xcb" in "" even though it was found.',
]
EVERY_LIBRARY = FRESH_DEBIAN_LDD.replace("=> not found", "=> /lib/x86_64-linux-gnu/installed.so (0x1)")


@pytest.fixture
def every_library(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """ldd finds every library the (fake) plugin needs."""
    tools = _fake_tools(tmp_path / "bin", EVERY_LIBRARY)
    monkeypatch.setenv("PATH", str(tools))
    monkeypatch.setattr(platform_check, "xcb_plugin", lambda: tmp_path)
    return tools


def test_a_fatal_message_on_missing_libraries_names_them(fresh_debian: Path) -> None:
    assert platform_check.explain_fatal(QT_FATAL, QT_BEFORE) == (
        "AFC Studio: Qt could not start its platform plugin (message above): the system libraries "
        f"{', '.join(FRESH_DEBIAN_MISSING)} are missing: install them as root with "
        f"`apt-get install -y {FRESH_DEBIAN_PACKAGES}` (`make displaydeps` does this). "
        "The command line works without a display: `afc-studio --help`."
    )


@pytest.mark.parametrize(("listens", "cause"), [
    (False, "no X server runs there, or it cannot be reached from here"),
    (True, "an X server listens there but refused this user (its cookie, XAUTHORITY, is missing or "
           "wrong, or the server lets no one else in)"),
    (None, "it did not answer"),
])
def test_a_fatal_message_on_an_unreachable_display_says_so(
    every_library: Path, monkeypatch: pytest.MonkeyPatch, listens: bool | None, cause: str
) -> None:
    # Qt names libxcb-cursor0 here too; with every library installed, the display is the cause.
    probed: list[str] = []
    monkeypatch.setattr(platform_check, "x_server_listens", lambda display: probed.append(display) or listens)
    before = ["could not connect to display :77", *QT_BEFORE]
    assert platform_check.explain_fatal(QT_FATAL, before, {"DISPLAY": ":77"}) == (
        f"AFC Studio: Qt could not start its platform plugin (message above): it could not connect "
        f"to the X display ':77' (DISPLAY): {cause}. Qt's line about libxcb-cursor0 is not the cause: "
        "every library its xcb platform needs is installed. The command line works without a display: "
        "`afc-studio --help`."
    )
    assert probed == [":77"]


def _free_display(family: int, address: Callable[[int], str | tuple[str, int]]) -> tuple[socket.socket, int]:
    """A listening socket where display N's server would be, for the first N nobody uses."""
    for number in range(4000, 4100):
        listener = socket.socket(family, socket.SOCK_STREAM)
        try:
            listener.bind(address(number))
        except OSError:
            listener.close()
            continue
        listener.listen(1)
        return listener, number
    raise AssertionError("displays 4000 to 4099 are all taken")


@pytest.mark.parametrize(("family", "address", "display"), [
    (socket.AF_UNIX, lambda n: f"\0/tmp/.X11-unix/X{n}", ":{}"),
    (socket.AF_UNIX, lambda n: f"\0/tmp/.X11-unix/X{n}", "unix:{}.0"),
    (socket.AF_INET, lambda n: ("127.0.0.1", 6000 + n), "127.0.0.1:{}"),
])
def test_x_server_listens_where_the_display_points(
    family: int, address: Callable[[int], str | tuple[str, int]], display: str
) -> None:
    listener, number = _free_display(family, address)
    with listener:
        assert platform_check.x_server_listens(display.format(number)) is True
    assert platform_check.x_server_listens(display.format(number)) is False


def test_a_display_of_another_form_is_not_probed() -> None:
    assert platform_check.x_server_listens("/private/tmp/launch-x/org.xquartz:0") is None


def test_other_fatal_messages_are_left_to_qt(every_library: Path) -> None:
    assert platform_check.explain_fatal("QWidget: Must construct a QApplication before a QWidget") is None


def test_qt_failing_to_start_its_platform_ends_in_our_words_with_exit_code_1(every_library: Path) -> None:
    # A platform Qt does not have fails as xcb without its libraries does: Qt's fatal message,
    # then abort() (exit code -6) unless the application's handler ends the process first.
    script = ("from afc_studio.qt.app import _say_why_qt_aborts, create_application\n"
              "_say_why_qt_aborts()\ncreate_application()\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120,
                          env={**os.environ, "QT_QPA_PLATFORM": "no-such-platform"})
    assert done.returncode == 1
    assert QT_FATAL in done.stderr
    assert done.stderr.rstrip().endswith(
        "AFC Studio: Qt could not start its platform plugin (message above): on Linux, the X11 plugin "
        "needs libxcb-cursor0 and the other xcb libraries (`make displaydeps` installs them). "
        "The command line works without a display: `afc-studio --help`.")
