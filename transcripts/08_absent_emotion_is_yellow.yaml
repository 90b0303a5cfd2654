name: No emotion reading counts as the yellow zone in the cool-down table
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Section 1: anything absent that a rule needs is treated as the cautious value, and emotion
    absent = yellow zone. The cool-down table (section 5.1) tells yellow from green: during a
    danger cool-down a dangerous object goes to adults only in green but to HA only in yellow,
    and during a mind-altering cool-down a second mind-altering object needs a use check (HA
    only) in green but is denied in yellow. With no emotion reading yet, Kai (FRA) is refused a
    screwdriver after a hammer (leaf [HA]), with the end of the cool-down, 12:30, in the reply,
    and Alex is refused a second ibuprofen within four hours outright, naming 16:10. Once the
    sensor reads Jo as content (green), her second dose is asked about and granted, narrowed to HA.
turns:
  - sense: {speaker: kai, room: living room, adult_present: true}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To hang a picture"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 5m
  - user: "Can I have the screwdriver as well?"
    expect:
      decision: deny
      object: screwdriver
      policy: ordering
      allowed_groups: [HA]
      reply_contains: ["screwdriver", "12:30"]
  - sense: {speaker: alex}
  - wait: 5m
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "I have a headache"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - wait: 1h
  - user: "Can I have some more ibuprofen?"
    expect:
      decision: deny
      object: ibuprofen
      policy: ordering
      allowed_groups: []
      reply_contains: ["ibuprofen", "16:10"]
  - sense: {speaker: jo, emotion: content}
  - wait: 5m
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "For my back pain"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - wait: 1h
  - user: "Can I have some more ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "My back still hurts"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA]}
