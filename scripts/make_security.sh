#!/usr/bin/env bash
# Makes the DDS Security material of one run (OMG DDS Security 1.1, Cyclone DDS's builtin
# plugins PKI-DH / Permissions / AES-GCM-GMAC) with openssl: a throwaway certificate authority, an
# identity certificate and private key per node, a signed governance document (discovery,
# liveliness and every topic's data protected: encrypted and authenticated, messages signed,
# unauthenticated participants refused) and a signed permissions document per node (its domain,
# the run id as its only partition, and only the topics that node publishes and subscribes).
#
#   scripts/make_security.sh RUN_DIR --domain D --run-id R [options]
#
#   --days N            validity of the certificates and permissions [days] (default 7)
#   --install-dir DIR   absolute path the security folder will have on the hosts that run the
#                       nodes (default RUN_DIR/security): the Cyclone profiles name files by it
#   --nodes "A B ..."   the nodes (default "fluid_node structure_node coupler_node")
#
# Writes RUN_DIR/security/:
#   ca_cert.pem                 the CA's certificate (identity CA and permissions CA): public,
#                               copy to every host
#   ca_key.pem                  the CA's private key: SECRET, stays here (needed only to sign more)
#   governance.xml, .p7s        the domain's rules, and the same signed by the CA: public
#   NODE/cert.pem               NODE's identity certificate (subject CN=NODE): public
#   NODE/key.pem                NODE's private key: SECRET, only on the host that runs NODE
#   NODE/permissions.xml, .p7s  what NODE may publish and subscribe, signed: public
#   NODE/security.xml           the Cyclone configuration fragment of NODE: give it to NODE
#                               after its network profile, --dds-profile HOST.xml,NODE/security.xml
# The folder is mode 700 and the keys 600. Exit 77 when openssl or Cyclone's security plugins are
# missing. docs/protocol.md, "DDS Security"; README, "Two hosts".
set -euo pipefail

script=make_security.sh
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "${BASH_SOURCE[0]}"; }

run_dir=""
domain=""
run_id=""
days=7
install_dir=""
nodes="fluid_node structure_node coupler_node"
while (($#)); do
  case "$1" in
    --domain) domain=${2:-}; shift ;;
    --run-id) run_id=${2:-}; shift ;;
    --days) days=${2:-}; shift ;;
    --install-dir) install_dir=${2:-}; shift ;;
    --nodes) nodes=${2:-}; shift ;;
    -h|--help) usage; exit 0 ;;
    --*) echo "$script: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [ -z "$run_dir" ] || { echo "$script: one RUN_DIR only ('$run_dir', then '$1')" >&2; exit 2; }; run_dir=$1 ;;
  esac
  shift
done
[ -n "$run_dir" ] || { echo "$script: give the run folder (RUN_DIR); see --help" >&2; exit 2; }
[[ "$domain" =~ ^[0-9]+$ ]] && ((domain <= 230)) ||
  { echo "$script: --domain '$domain': give the run's DDS domain id, 0..230" >&2; exit 2; }
[ -n "$run_id" ] && [[ "$run_id" != *[\*\?\[\]\\\<\>\&\"\']* ]] ||
  { echo "$script: --run-id '$run_id': give the run's id (no * ? [ ] \\ < > & \" ')" >&2; exit 2; }
[[ "$days" =~ ^[1-9][0-9]*$ ]] || { echo "$script: --days '$days': give a whole number of days >= 1" >&2; exit 2; }
# Exit 77 (what tests take for "skipped"): a tool or the plugins are missing on this machine.
command -v openssl >/dev/null 2>&1 || { echo "$script: openssl is missing (scripts/setup.sh installs it)" >&2; exit 77; }

# Cyclone's builtin security plugins (Debian: package libddsc0debian, not on the loader's path).
plugin_dir=""
for d in $(dpkg -L libddsc0debian 2>/dev/null | sed -n 's:/libdds_security_auth\.so$::p') /usr/lib/*/libddsc0debian /usr/lib/*; do
  if [ -f "$d/libdds_security_auth.so" ] && [ -f "$d/libdds_security_ac.so" ] && [ -f "$d/libdds_security_crypto.so" ]; then
    plugin_dir=$d
    break
  fi
done
[ -n "$plugin_dir" ] || { echo "$script: Cyclone's DDS Security plugins (libdds_security_*.so) not found: install libddsc0debian (scripts/setup.sh)" >&2; exit 77; }

mkdir -p "$run_dir"
sec=$(cd "$run_dir" && pwd)/security
[ -n "$install_dir" ] || install_dir=$sec
[[ "$install_dir" = /* ]] || { echo "$script: --install-dir '$install_dir': give an absolute path" >&2; exit 2; }
rm -rf "$sec"
mkdir -m 700 "$sec"
umask 077
log="$sec/openssl.log"
ossl() { openssl "$@" >>"$log" 2>&1 || { echo "$script: openssl $1 failed (see $log)" >&2; exit 1; }; }

# Permissions are valid from an hour ago (clocks of two hosts differ a little) for --days.
now=$(date -u +%s)
not_before=$(date -u -d "@$((now - 3600))" +%Y-%m-%dT%H:%M:%S)
not_after=$(date -u -d "@$((now + days * 86400))" +%Y-%m-%dT%H:%M:%S)

# The CA: ECDSA P-256 (Cyclone's PKI-DH takes RSA 2048 or P-256), self-signed.
ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$sec/ca_key.pem"
ossl req -x509 -new -sha256 -key "$sec/ca_key.pem" -days "$days" -out "$sec/ca_cert.pem" \
  -subj "/O=aeroelastic-lco/OU=throwaway run CA/CN=aeroelastic-lco run CA $(date -u +%Y%m%dT%H%M%SZ)-$$"

cat >"$sec/governance.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- The rules of DDS domain $domain for this run: only authenticated participants with
     permissions may join; discovery and liveliness messages are encrypted; every RTPS message is
     signed; every topic's data is encrypted and authenticated (AES-GCM), its submessages signed,
     and reading or writing it needs a permissions grant. -->
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      <domains><id>$domain</id></domains>
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>SIGN</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>SIGN</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
EOF
ossl smime -sign -in "$sec/governance.xml" -text -out "$sec/governance.p7s" -signer "$sec/ca_cert.pem" -inkey "$sec/ca_key.pem"

# What each node publishes and subscribes (idl/transport/coupling.hpp, docs/protocol.md "Topics").
topics_of() {
  case "$1:$2" in
    fluid_node:publish) echo aero_announcement aero_fluid_mesh aero_fluid_pressure aero_status ;;
    fluid_node:subscribe) echo aero_announcement aero_command aero_fluid_displacement ;;
    structure_node:publish) echo aero_announcement aero_structure_mesh aero_structure_displacement aero_status ;;
    structure_node:subscribe) echo aero_announcement aero_command aero_structure_loads ;;
    coupler_node:publish) echo aero_announcement aero_command aero_fluid_displacement aero_structure_loads ;;
    coupler_node:subscribe) echo aero_announcement aero_fluid_mesh aero_structure_mesh aero_fluid_pressure \
                              aero_structure_displacement aero_status ;;
    *) echo "$script: no topics known for node '$1'" >&2; exit 2 ;;
  esac
}
rule() {
  local what=$1 node=$2 t
  echo "        <$what>"
  echo "          <topics>"
  for t in $(topics_of "$node" "$what"); do echo "            <topic>$t</topic>"; done
  echo "          </topics>"
  echo "          <partitions><partition>$run_id</partition></partitions>"
  echo "        </$what>"
}

cat >"$sec/node_cert.ext" <<EOF
basicConstraints = critical, CA:FALSE
keyUsage = critical, digitalSignature, keyAgreement
EOF
for n in $nodes; do
  topics_of "$n" publish >/dev/null
  mkdir -m 700 "$sec/$n"
  ossl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$sec/$n/key.pem"
  ossl req -new -sha256 -key "$sec/$n/key.pem" -out "$sec/$n/cert.csr" -subj "/O=aeroelastic-lco/CN=$n"
  ossl x509 -req -sha256 -in "$sec/$n/cert.csr" -CA "$sec/ca_cert.pem" -CAkey "$sec/ca_key.pem" \
    -CAcreateserial -days "$days" -extfile "$sec/node_cert.ext" -out "$sec/$n/cert.pem"
  rm -f "$sec/$n/cert.csr"
  subject=$(openssl x509 -noout -subject -nameopt RFC2253 -in "$sec/$n/cert.pem" | sed 's/^subject=//')
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<!-- What $n may do in run '$run_id' on DDS domain $domain; everything else is denied. -->"
    echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"'
    echo '     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
    echo '  <permissions>'
    echo "    <grant name=\"$n\">"
    echo "      <subject_name>$subject</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    echo '      <allow_rule>'
    echo "        <domains><id>$domain</id></domains>"
    rule publish "$n"
    rule subscribe "$n"
    echo '      </allow_rule>'
    echo '      <default>DENY</default>'
    echo '    </grant>'
    echo '  </permissions>'
    echo '</dds>'
  } >"$sec/$n/permissions.xml"
  ossl smime -sign -in "$sec/$n/permissions.xml" -text -out "$sec/$n/permissions.p7s" \
    -signer "$sec/ca_cert.pem" -inkey "$sec/ca_key.pem"
  d="$install_dir"
  cat >"$sec/$n/security.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- DDS Security of $n in run '$run_id' (domain $domain), made by scripts/make_security.sh.
     Give it after the network profile: --dds-profile HOST.xml,$d/$n/security.xml -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <Security>
      <Authentication>
        <Library path="$plugin_dir/libdds_security_auth.so" initFunction="init_authentication" finalizeFunction="finalize_authentication"/>
        <IdentityCA>file:$d/ca_cert.pem</IdentityCA>
        <IdentityCertificate>file:$d/$n/cert.pem</IdentityCertificate>
        <PrivateKey>file:$d/$n/key.pem</PrivateKey>
      </Authentication>
      <Cryptographic>
        <Library path="$plugin_dir/libdds_security_crypto.so" initFunction="init_crypto" finalizeFunction="finalize_crypto"/>
      </Cryptographic>
      <AccessControl>
        <Library path="$plugin_dir/libdds_security_ac.so" initFunction="init_access_control" finalizeFunction="finalize_access_control"/>
        <PermissionsCA>file:$d/ca_cert.pem</PermissionsCA>
        <Governance>file:$d/governance.p7s</Governance>
        <Permissions>file:$d/$n/permissions.p7s</Permissions>
      </AccessControl>
    </Security>
  </Domain>
</CycloneDDS>
EOF
done
rm -f "$sec/node_cert.ext" "$sec/ca_cert.srl"
chmod 644 "$sec"/*.pem "$sec"/*.xml "$sec"/*.p7s "$sec"/*/cert.pem "$sec"/*/permissions.* "$sec"/*/security.xml
chmod 600 "$sec/ca_key.pem" "$sec"/*/key.pem
chmod 700 "$sec" "$sec"/*/
echo "$script: DDS Security for run '$run_id' on domain $domain in $sec (valid $days days; CA and node keys are secret)"
