#!/usr/bin/env bash
# Shows that the README's two set-up commands pass on a fresh Debian 12: builds a minbase root file system
# with debootstrap, copies in a clean clone of this repository (nothing else: no build tree, no
# node_modules, no shared/), and runs `bash scripts/run.sh` then `bash scripts/test.sh` there as root in
# a chroot, timing each. Not part of CI: it downloads a whole Debian and builds twice.
#
#   sudo bash scripts/fresh-debian-check.sh [--smoke] [--keep] [--reuse] [ROOT]
#     ROOT     where the root file system goes (default /var/tmp/slalom-fresh-debian; emptied first)
#     --smoke  stop after debootstrap and what `scripts/deps.sh --test` installs (no builds)
#     --keep   leave ROOT in place afterwards (it is removed by default)
#     --reuse  run the two commands in a ROOT an earlier `--smoke --keep` left (a new clone, no debootstrap):
#              splits the check in two where the machine is busy; the packages there are only deps.sh's
#
# The Debian mirror is the one this machine's apt uses, read from /etc/apt at run time.
set -euo pipefail

smoke=0
keep=0
reuse=0
root=/var/tmp/slalom-fresh-debian
for arg in "$@"; do
  case "$arg" in
    --smoke) smoke=1 ;;
    --keep) keep=1 ;;
    --reuse) reuse=1 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    -*) echo "fresh-debian-check: unknown option $arg" >&2; exit 2 ;;
    *) root="$arg" ;;
  esac
done
[ "$(id -u)" -eq 0 ] || { echo "fresh-debian-check: needs root (debootstrap, chroot, mount)" >&2; exit 2; }
repo="$(cd "$(dirname "$0")/.." && pwd)"

# The first Debian archive (not the security archive) that apt's sources name, deb822 or one-line style.
mirror_from_apt() {
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    awk '/^URIs:/ { for (i = 2; i <= NF; i++) if ($i !~ /security/) { print $i; exit } }' "$f"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk '$1 == "deb" { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { if ($i !~ /security/) print $i; break } }' "$f"
  done
}
mirror="$(mirror_from_apt | head -n 1)"
[ -n "$mirror" ] || { echo "fresh-debian-check: no Debian mirror found in /etc/apt" >&2; exit 2; }

if ! command -v debootstrap >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
fi

mounted=()
cleanup() {
  local i
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  if ((keep == 0)); then rm -rf --one-file-system "$root"; else echo "root file system kept in $root"; fi
}
trap cleanup EXIT

seconds() { date +%s; }
report=()
step() {  # step NAME COMMAND...: runs and times a step, recording the result
  local name="$1" start status=0
  shift
  echo "==> $name"
  start=$(seconds)
  "$@" || status=$?
  report+=("$name: exit $status, $(($(seconds) - start)) s")
  echo "<== $name: exit $status after $(($(seconds) - start)) s"
  return "$status"
}

if ((reuse)); then
  [ -x "$root/usr/bin/apt-get" ] || { echo "fresh-debian-check: --reuse: no root file system in $root" >&2; exit 2; }
  rm -rf "$root/root/slalom-studio"
else
  rm -rf --one-file-system "$root"
  mkdir -p "$root"
  step "debootstrap (minbase, bookworm)" debootstrap --variant=minbase bookworm "$root" "$mirror"
fi

for fs in proc sys dev dev/pts; do
  mkdir -p "$root/$fs"
  case "$fs" in
    proc) mount -t proc proc "$root/proc" ;;
    sys) mount -t sysfs sys "$root/sys" ;;
    *) mount --bind "/$fs" "$root/$fs" ;;
  esac
  mounted+=("$root/$fs")
done
# The chroot uses this machine's network, so it takes this machine's network settings: the resolver, and
# the local CA certificates of a network that re-signs TLS (a proxy's CA), which apt, git and npm then trust.
cp -L /etc/resolv.conf "$root/etc/resolv.conf"
extra_env=()
local_cas=(/usr/local/share/ca-certificates/*.crt)
if [ -e "${local_cas[0]}" ]; then
  mkdir -p "$root/usr/local/share/ca-certificates"
  cp -L "${local_cas[@]}" "$root/usr/local/share/ca-certificates/"
  cat "${local_cas[@]}" >"$root/etc/ssl-local-cas.pem"
  extra_env=(NODE_EXTRA_CA_CERTS=/etc/ssl-local-cas.pem)
fi

# A clean clone of the committed HEAD: what a user gets, not this working tree.
git clone --quiet --no-hardlinks "$repo" "$root/root/slalom-studio"
in_root() { chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb LANG=C.UTF-8 "${extra_env[@]}" "$@"; }

status=0
if ((smoke)); then
  # deps.sh needs only bash and apt, which minbase has; --test is what scripts/test.sh installs.
  step "scripts/deps.sh --test" in_root bash -c 'cd /root/slalom-studio && bash scripts/deps.sh --test' || status=$?
else
  step "bash scripts/run.sh" in_root bash -c 'cd /root/slalom-studio && bash scripts/run.sh' || status=$?
  step "bash scripts/test.sh" in_root bash -c 'cd /root/slalom-studio && bash scripts/test.sh' || status=$?
fi

echo
echo "fresh Debian 12 check ($(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)):"
printf '  %s\n' "${report[@]}"
exit "$status"
