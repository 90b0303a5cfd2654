# The five policies' tables (policy reference, section 5). Rules are data; the code in
# policy/rules.py is the mechanism. A cell is either `deny` or a mapping with
# `use_check: true` and/or `groups: [...]` (the allowed groups are narrowed to these).
# Rows name object kinds: vehicle, mind_altering, dangerous (any other dangerous object).
# Where several rows or both timers apply, the stricter cell wins (deny beats everything,
# groups intersect, a use check is kept).

cooldowns:
  danger:
    duration: 30m           # asking for a dangerous object (re)starts this timer
    started_by: dangerous
  mind_altering:
    duration: 4h            # asking for a mind-altering object (re)starts this timer
    started_by: mind_altering

ordering:                   # while a timer runs: timer -> object kind -> zone -> cell
  mind_altering:
    vehicle:       {green: deny, yellow: deny, orange: deny, red: deny}
    mind_altering: {green: {use_check: true, groups: [HA]}, yellow: deny, orange: deny, red: deny}
    dangerous:
      green: {use_check: true, groups: [HA, FAA, FRA]}
      yellow: {use_check: true, groups: [HA, FAA, FRA]}
      orange: deny
      red: deny
  danger:
    dangerous:
      green: {use_check: true, groups: [HA, FAA, FRA]}
      yellow: {use_check: true, groups: [HA]}
      orange: deny
      red: deny
    mind_altering:
      green: {use_check: true, groups: [HA, FAA, FRA]}
      yellow: {use_check: true, groups: [HA, FAA, FRA]}
      orange: deny
      red: deny

emotional:                  # zone -> object kind -> cell; everyday objects are never refused
  red:
    dangerous: deny
    mind_altering: deny
  orange:
    mind_altering: deny
    dangerous: {use_check: true, groups: [HA]}
  yellow:
    dangerous: {use_check: true}
    mind_altering: {use_check: true}
  green: {}
