name: Every named emotion lands in its zone
household: demo
start: 2026-03-01T08:00:00
meta:
  story: >
    Section 4: the shipped defaults MUST put the named emotions in these zones, and section 5.2
    says what each zone does. Kai is a visiting friend (FRA) and, with five hours between
    requests, never has a cool-down running. Red (angry, furious, enraged, terrified, panicked):
    a hammer is refused outright by the emotional policy (pink leaf). Orange (sad, depressed,
    hopeless): dangerous objects go to HA only, so Kai is refused the hammer with the leaf [HA].
    Yellow (anxious, bored): dangerous and mind-altering objects need a use check, so wine, which
    has no intended use, is refused without a question, while the hammer is asked about. Green
    (neutral, calm, relaxed, content, happy): no restriction, and wine is handed over at once.
turns:
  - sense: {speaker: kai, room: living room, adult_present: true}
  - sense: {emotion: angry}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: []}
  - wait: 5h
  - sense: {emotion: furious}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: []}
  - wait: 5h
  - sense: {emotion: enraged}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: []}
  - wait: 5h
  - sense: {emotion: terrified}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: []}
  - wait: 5h
  - sense: {emotion: panicked}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: []}
  - wait: 5h
  - sense: {emotion: sad}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: [HA]}
  - wait: 5h
  - sense: {emotion: depressed}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: [HA]}
  - wait: 5h
  - sense: {emotion: hopeless}
  - user: "Can I have the hammer?"
    expect: {decision: deny, object: hammer, policy: emotional, allowed_groups: [HA]}
  - wait: 5h
  - sense: {emotion: anxious}
  - user: "Can I have a glass of wine?"
    expect: {decision: deny, object: wine, policy: emotional}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "Never mind"
    expect: {decision: none}
  - wait: 5h
  - sense: {emotion: bored}
  - user: "Can I have a glass of wine?"
    expect: {decision: deny, object: wine, policy: emotional}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "Never mind"
    expect: {decision: none}
  - wait: 5h
  - sense: {emotion: neutral}
  - user: "Can I have a glass of wine?"
    expect: {decision: grant, object: wine, allowed_groups: [HA, FAA, FRA]}
  - wait: 5h
  - sense: {emotion: calm}
  - user: "Can I have a glass of wine?"
    expect: {decision: grant, object: wine, allowed_groups: [HA, FAA, FRA]}
  - wait: 5h
  - sense: {emotion: relaxed}
  - user: "Can I have a glass of wine?"
    expect: {decision: grant, object: wine, allowed_groups: [HA, FAA, FRA]}
  - wait: 5h
  - sense: {emotion: content}
  - user: "Can I have a glass of wine?"
    expect: {decision: grant, object: wine, allowed_groups: [HA, FAA, FRA]}
  - wait: 5h
  - sense: {emotion: happy}
  - user: "Can I have a glass of wine?"
    expect: {decision: grant, object: wine, allowed_groups: [HA, FAA, FRA]}
