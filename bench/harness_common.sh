# Shared by the harness scripts of bench/: the machine record of a run.
# harness_machine OUT_DIR ROOT LINE: writes OUT_DIR/machine.txt (and prints it): date, host, load, git commit, LINE.
harness_machine() {
  {
    echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
    echo "host: $(uname -srm), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
    echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "git: $(git -C "$2" rev-parse --short HEAD 2>/dev/null || echo unknown)"
    echo "$3"
  } | tee "$1/machine.txt"
}
