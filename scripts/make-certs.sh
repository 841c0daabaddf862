#!/usr/bin/env bash
# Make the certificates of a Baton cell: one CA and one certificate per role, for mutual TLS
# with the Zenoh router (deploy/zenohd.json5 grants rights by certificate common name).
#
#   scripts/make-certs.sh [OUT_DIR] [ROLE ...]
#
# OUT_DIR (default: ./certs) receives
#   ca.pem, ca.key                        the cell's CA (keep ca.key OFF the cell's machines)
#   <role>.pem, <role>.key                one per role, common name = the role
# Roles default to: router planner executor viewer client operator. The router's
# certificate names the hosts processes dial (router, localhost, 127.0.0.1; add more with
# BATON_CERT_HOSTS, comma-separated DNS names or IP addresses).
#
# An existing CA in OUT_DIR is reused (so a role can be re-issued alone, e.g. a new client:
# `scripts/make-certs.sh certs client`; it needs ca.key, and stops if ca.pem is there without
# it rather than make a new CA); an existing role certificate is replaced. Only the
# router's certificate is a server's (extendedKeyUsage serverAuth); the roles' are clients'.
# Certificates last BATON_CERT_DAYS days (default 365). Rotation: deploy/README.md.
set -euo pipefail

out=${1:-certs}
shift || true
roles=("$@")
if [ ${#roles[@]} -eq 0 ]; then
  roles=(router planner executor viewer client operator)
fi
days=${BATON_CERT_DAYS:-365}
hosts=${BATON_CERT_HOSTS:-}

command -v openssl >/dev/null || { echo "make-certs.sh: openssl is not installed" >&2; exit 1; }
mkdir -p "$out"
umask 077

if [ -f "$out/ca.pem" ] && [ ! -f "$out/ca.key" ]; then
  # Making a new CA here would replace the one every certificate of the cell trusts.
  echo "make-certs.sh: $out/ca.pem exists but $out/ca.key does not: re-issuing a certificate" \
    "needs the CA's key (kept off the cell's machines); run this where ca.key is, or move" \
    "ca.pem away to make a new CA (then re-issue every role's certificate)" >&2
  exit 2
fi
if [ ! -f "$out/ca.pem" ] && [ -f "$out/ca.key" ]; then
  echo "make-certs.sh: $out/ca.key exists but $out/ca.pem does not: put the CA's certificate" \
    "back, or move ca.key away to make a new CA" >&2
  exit 2
fi
if [ ! -f "$out/ca.pem" ]; then
  openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes \
    -keyout "$out/ca.key" -out "$out/ca.pem" -days "$((days * 3))" \
    -subj "/CN=baton-cell-ca" \
    -addext "basicConstraints=critical,CA:TRUE,pathlen:0" \
    -addext "keyUsage=critical,keyCertSign,cRLSign" 2>/dev/null
  echo "made CA $out/ca.pem"
fi

for role in "${roles[@]}"; do
  case "$role" in
    *[!a-z0-9-]*|"") echo "make-certs.sh: role '$role' must be lower-case letters, digits, '-'" >&2; exit 2 ;;
  esac
  san="DNS:$role"
  if [ "$role" = router ]; then
    san="DNS:router,DNS:localhost,IP:127.0.0.1"
    IFS=',' read -r -a extra <<<"$hosts"
    for h in "${extra[@]}"; do
      [ -z "$h" ] && continue
      if [[ "$h" =~ ^[0-9.]+$ || "$h" == *:* ]]; then san="$san,IP:$h"; else san="$san,DNS:$h"; fi
    done
  fi
  usage=clientAuth  # only the router accepts TLS connections: no role can pose as it
  [ "$role" = router ] && usage=serverAuth,clientAuth
  ext=$(mktemp)
  trap 'rm -f "$ext"' EXIT
  cat >"$ext" <<CONF
basicConstraints=critical,CA:FALSE
keyUsage=critical,digitalSignature,keyEncipherment
extendedKeyUsage=$usage
subjectAltName=$san
CONF
  openssl req -newkey ec -pkeyopt ec_paramgen_curve:P-256 -nodes \
    -keyout "$out/$role.key" -out "$out/$role.csr" -subj "/CN=$role" 2>/dev/null
  openssl x509 -req -in "$out/$role.csr" -CA "$out/ca.pem" -CAkey "$out/ca.key" \
    -CAcreateserial -out "$out/$role.pem" -days "$days" -extfile "$ext" 2>/dev/null
  rm -f "$out/$role.csr" "$ext"
  # PKCS#8 keys: what rustls (inside Zenoh) reads most reliably.
  openssl pkcs8 -topk8 -nocrypt -in "$out/$role.key" -out "$out/$role.key.tmp"
  mv "$out/$role.key.tmp" "$out/$role.key"
  echo "made $role certificate $out/$role.pem (CN=$role, $san)"
done
chmod 0644 "$out"/*.pem
