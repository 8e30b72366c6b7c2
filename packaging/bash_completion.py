#!/usr/bin/env python3
"""Writes heatcover's bash completion script from the built binary's own --help, so that the
completion lists exactly the commands and options that --help shows.

    bash_completion.py HEATCOVER OUT

Commands come from `heatcover --help`, each command's options (and whether they take a
value) from `heatcover COMMAND --help`, bench's benchmarks from `heatcover bench --help`.
The choices (planners, export formats, heat profiles) are asked of the binary being
completed at completion time (`plan --algorithms`, `export --formats`, `classify --profiles`),
so they always match the heatcover installed. Anything else that takes a value completes
file names.
"""
import re
import subprocess
import sys

# An option line of a Boost.Program_options table: "  -o [ --output ] arg   text",
# "  --seed arg (=1)  text", "  --return   text".
OPTION = re.compile(r"^  (?:-(\w) \[ --([\w-]+) \]|--([\w-]+))( arg)?(?:\s|$)")


def run(binary, *args):
    return subprocess.run([binary, *args], check=True, capture_output=True, text=True).stdout


def section(text, title):
    """The first words of the indented lines under `title:` (until a blank line)."""
    names, inside = [], False
    for line in text.splitlines():
        if line.strip() == title + ":" or line.startswith(title + ":"):
            inside = True
            continue
        if inside:
            if not line.strip():
                break
            if line.startswith("  "):
                names.append(line.split()[0])
    return names


def options(text):
    """(all option spellings, the spellings that take a value)."""
    words, valued = [], []
    for line in text.splitlines():
        m = OPTION.match(line)
        if not m:
            continue
        short, long_a, long_b, arg = m.groups()
        name = long_a or long_b
        spellings = (["-" + short] if short else []) + ["--" + name]
        # GDAL's single-dash spelling of -of, -co and -t_srs, which heatcover accepts too.
        if name in ("of", "co", "t_srs"):
            spellings.insert(0, "-" + name)
        words += spellings
        if arg:
            valued += spellings
    return words, valued


def ident(name):
    return re.sub(r"\W", "_", name)


def main():
    binary, out = sys.argv[1], sys.argv[2]
    commands = section(run(binary, "--help"), "Commands")
    if not commands:
        sys.exit("bash_completion.py: no commands in heatcover --help")
    lines = [
        "# bash completion for heatcover: commands, options, choices and file names.",
        "# Generated at build time from heatcover's --help (packaging/bash_completion.py).",
        "_heatcover_commands='%s'" % " ".join(commands),
    ]
    benchmarks = []
    for cmd in commands:
        text = run(binary, cmd, "--help")
        if cmd == "bench":
            benchmarks = section(text, "Benchmarks")
            lines.append("_heatcover_benchmarks='%s'" % " ".join(benchmarks))
            for b in benchmarks:
                words, valued = options(run(binary, cmd, b, "--help"))
                lines.append("_heatcover_opts_bench_%s='%s'" % (ident(b), " ".join(words)))
                lines.append("_heatcover_args_bench_%s=' %s '" % (ident(b), " ".join(valued)))
            continue
        words, valued = options(text)
        lines.append("_heatcover_opts_%s='%s'" % (ident(cmd), " ".join(words)))
        lines.append("_heatcover_args_%s=' %s '" % (ident(cmd), " ".join(valued)))
    lines.append(BODY)
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")


BODY = r'''
# Choices asked of the heatcover being completed (the first word of the line).
_heatcover_choices() {
  local bin=$1 opt=$2 cmd=$3
  case "$opt" in
    --algorithm) "$bin" plan --algorithms 2>/dev/null | cut -f1 ;;
    --profile) "$bin" classify --profiles 2>/dev/null ;;
    --table) echo worldcover ;;
    --vehicle) printf '%s\n' quadcopter paper ;;
    --order) printf '%s\n' sequential round-robin ;;
    -of|--of|--format|--formats)
      [ "$cmd" = export ] && "$bin" export --formats 2>/dev/null | awk '{print $1}' ;;
  esac
}

_heatcover() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}
  local bin=${COMP_WORDS[0]} cmd=${COMP_WORDS[1]} key
  COMPREPLY=()
  if [ "$COMP_CWORD" -eq 1 ]; then
    COMPREPLY=($(compgen -W "$_heatcover_commands --help --version" -- "$cur"))
    return 0
  fi
  key=$cmd
  if [ "$cmd" = bench ]; then
    if [ "$COMP_CWORD" -eq 2 ]; then
      COMPREPLY=($(compgen -W "$_heatcover_benchmarks" -- "$cur"))
      return 0
    fi
    key=bench_${COMP_WORDS[2]}
  fi
  key=${key//[^a-zA-Z0-9_]/_}
  local opts_var=_heatcover_opts_$key args_var=_heatcover_args_$key
  local opts=${!opts_var-} args=${!args_var-}
  if [ -n "$prev" ] && [[ "$args" == *" $prev "* ]]; then
    local choices
    choices=$(_heatcover_choices "$bin" "$prev" "$cmd")
    if [ -n "$choices" ]; then
      COMPREPLY=($(compgen -W "$choices" -- "$cur"))
      # A profile, table or vehicle can also be a file.
      case "$prev" in --profile|--table|--vehicle) COMPREPLY+=($(compgen -f -- "$cur")) ;; esac
    else
      COMPREPLY=($(compgen -f -- "$cur"))
    fi
    compopt -o filenames 2>/dev/null
    return 0
  fi
  if [[ "$cur" == -* ]]; then
    COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    return 0
  fi
  COMPREPLY=($(compgen -f -- "$cur"))
  compopt -o filenames 2>/dev/null
  return 0
}
complete -F _heatcover heatcover'''

if __name__ == "__main__":
    main()
