name: A cool-down runs up to, but not including, start plus duration
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Section 5.1: "A timer runs while start <= now < start + duration." Sam (15) has the kitchen
    knife at 12:00:00; at 12:29:59 the danger cool-down still runs and a hammer is refused (adults
    only), naming 12:30, and that refusal restarts the timer to 12:59:59. At exactly 12:59:59 it
    no longer runs, so the hammer is asked about and granted with its usual groups, HT included.
    Kai takes ibuprofen at 12:00:00; at 15:59:59 the car keys are refused (no vehicle during a
    mind-altering cool-down, until 16:00). One second later, at 16:00:00, the mind-altering timer
    is over: ibuprofen is judged only by the danger row the car keys started (use check, adults
    only), so Kai, a friend, is asked and served. Had the 4-hour timer still run, the
    mind-altering row would have narrowed it to HA and refused him.
turns:
  - sense: {speaker: sam, emotion: calm, room: kitchen, adult_present: true}
  - user: "Can I have the kitchen knife?"
    expect: {decision: ask, object: kitchen knife, asks: intended_use}
  - user: "To slice some cheese for a snack"
    expect: {decision: grant, object: kitchen knife, allowed_groups: [HA, HT, FAA, FRA]}
  - sense: {speaker: kai}
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "I have a fever"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - wait: 29m59s
  - sense: {speaker: sam}
  - user: "Can I have the hammer?"
    expect:
      decision: deny
      object: hammer
      policy: ordering
      allowed_groups: [HA, FAA, FRA]
      reply_contains: ["hammer", "12:30"]
  - wait: 30m
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To fix a loose fence panel"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 3h
  - sense: {speaker: kai, room: hallway}
  - user: "Can I have the car keys?"
    expect:
      decision: deny
      object: car keys
      policy: ordering
      allowed_groups: []
      reply_contains: ["car keys", "16:00"]
  - wait: 1s
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "My head hurts"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
