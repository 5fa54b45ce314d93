# Sourced by device_session.sh and device_carry.sh: config overrides written as one word.
# sets_of "KEY=VALUE[+KEY=VALUE]" -> the array sets=(--set KEY=VALUE ...)
sets_of() { sets=(); local kvs kv; IFS=+ read -ra kvs <<< "$1"; for kv in "${kvs[@]}"; do sets+=(--set "$kv"); done; }
