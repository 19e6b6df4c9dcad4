#!/usr/bin/env bash
# Certificates for the TLS tests, made at test time with openssl: a CA, a server certificate for
# 127.0.0.1 and localhost, and a client certificate, all signed by the CA, valid for one day.
#   make_test_certs.sh <directory>
set -euo pipefail
dir="$1"
mkdir -p "$dir" && cd "$dir"
quiet() { "$@" > /dev/null 2>&1 || { echo "make_test_certs: $* failed" >&2; "$@"; exit 1; }; }
quiet openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj "/CN=m3plan test CA" -keyout ca.key -out ca.crt
quiet openssl req -newkey rsa:2048 -nodes -subj "/CN=localhost" -keyout server.key -out server.csr
printf 'subjectAltName=IP:127.0.0.1,DNS:localhost\n' > server.ext
quiet openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 1 -extfile server.ext -out server.crt
quiet openssl req -newkey rsa:2048 -nodes -subj "/CN=m3plan test client" -keyout client.key -out client.csr
quiet openssl x509 -req -in client.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 1 -out client.crt
# A CA nobody trusts, for a client certificate the server must refuse.
quiet openssl req -x509 -newkey rsa:2048 -nodes -days 1 -subj "/CN=stranger" -keyout stranger.key -out stranger.crt
