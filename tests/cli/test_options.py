"""The options of every command come from one table per command
(cli/io/args.h, cli_spec): `viscodea help COMMAND` is written from it, and
the man page's list of each command's options must name the same options,
no more, no fewer. Also the parser's shared behaviour: --opt=VALUE, a
missing value, an unknown option, a bad number."""

import re

import pytest

from cli_helpers import DOCS, HYDROGEL, run

COMMANDS = ["run", "paper", "fit", "sweep", "stability"]


def help_options(command):
    """The options `viscodea help COMMAND` lists: {"--set", "-o", "--output", ...}."""
    proc = run("help", command)
    assert proc.returncode == 0, proc.stderr
    text = proc.stdout
    assert "\nOptions:\n" in text
    opts = set()
    for line in text.split("\nOptions:\n", 1)[1].splitlines():
        m = re.match(r"^  (-\w)?(?:, )?(--[\w-]+)?(?=[ \n]|$)", line + "\n")
        if m and (m.group(1) or m.group(2)):
            opts |= {g for g in m.groups() if g}
    return opts - {"-h", "--help"}


def man_options(command):
    """The options the man page's "Options of COMMAND" section documents."""
    man = (DOCS / "viscodea.1").read_text()
    m = re.search(r"^\.SS Options of %s\n(.*?)(?=^\.S[SH] )" % command, man, re.S | re.M)
    assert m, "docs/viscodea.1 has no section 'Options of %s'" % command
    opts = set()
    lines = m.group(1).splitlines()
    for prev, line in zip([""] + lines, lines):
        # an option is the tag of a .TP (or .TQ) item: the line after it
        if prev.startswith((".TP", ".TQ")):
            opts |= set(re.findall(r"(?<![\w-])(\\-\\-[\w\\-]+|\\-\w)(?![\w\\])", line))
    return {o.replace("\\-", "-") for o in opts}


@pytest.mark.parametrize("command", COMMANDS)
def test_help_and_man_page_list_the_same_options(command):
    from_help = help_options(command)
    assert from_help, command
    assert man_options(command) == from_help


@pytest.mark.parametrize("command", COMMANDS)
def test_cli_md_names_every_option(command):
    """docs/cli.md, or the command's own page (docs/fit.md, docs/sweep.md), names each one."""
    md = (DOCS / "cli.md").read_text()
    if (DOCS / ("%s.md" % command)).exists():
        md += (DOCS / ("%s.md" % command)).read_text()
    for opt in sorted(help_options(command)):
        if opt.startswith("--"):
            assert opt in md, (command, opt)


def test_help_columns():
    """Each option's help starts in one column; a long option line puts
    its help on the next line, in that column."""
    for command in COMMANDS:
        body = run("help", command).stdout.split("\nOptions:\n", 1)[1]
        for line in body.splitlines():
            if not line.startswith("  ") or line.strip() == "":
                break
            if line.startswith("  -") and len(line.split("  ")[1]) < 24:
                assert line[27] != " " and line[26] == " ", (command, line)


def test_value_forms(tmp_path):
    a = run("run", HYDROGEL, "--set", "voltage.cycles=2", "--cycles-csv", tmp_path / "a.csv")
    b = run("run", HYDROGEL, "--set=voltage.cycles=2", "--cycles-csv=%s" % (tmp_path / "b.csv"))
    assert a.returncode == 0 and b.returncode == 0, (a.stderr, b.stderr)
    assert (tmp_path / "a.csv").read_text() == (tmp_path / "b.csv").read_text()


@pytest.mark.parametrize("args, words", [
    (["run", HYDROGEL, "--cycles-csv"], ["run: option '--cycles-csv' needs a value"]),
    (["run", HYDROGEL, "--jsn"], ["run: unknown option '--jsn'"]),
    (["stability", HYDROGEL, "--points", "x"], ["stability: --points x: expected a whole number from 2"]),
    (["fit", HYDROGEL, "--free", "equilibrium.mu", "--xtol", "small"], ["fit: --xtol small: expected a number"]),
    (["paper", "extra"], ["paper: unexpected argument 'extra'"]),
    (["sweep", "--vary", "voltage.peak=1,2"], ["sweep: no configuration file"]),
    (["run", "--json=1", HYDROGEL], ["run: unknown option '--json=1'"]),
])
def test_usage_errors(args, words):
    proc = run(*args)
    assert proc.returncode == 1, proc.stderr
    for w in words:
        assert w in proc.stderr, proc.stderr
