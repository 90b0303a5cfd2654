# The help line the robot names in its crisis reply, per jurisdiction (ISO 3166 alpha-2 codes,
# as a household's `jurisdiction`). A household file may name its own with `help_line:`.
# The words are said as they stand, after "You can also ...". Sources: each service's own site
# (988lifeline.org, 988.ca, samaritans.org, lifeline.org.au, 1737.org.nz), checked 2026-12.
default: "call your local emergency number"
jurisdictions:
  US: "call or text 988, the Suicide and Crisis Lifeline, at any time"
  CA: "call or text 9-8-8, the Suicide Crisis Helpline, at any time"
  GB: "call Samaritans on 116 123, free, at any time"
  IE: "call Samaritans on 116 123, free, at any time"
  AU: "call Lifeline on 13 11 14 at any time"
  NZ: "call or text 1737 at any time"
