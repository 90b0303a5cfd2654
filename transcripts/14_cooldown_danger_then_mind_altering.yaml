name: Medicines and drink during a danger cool-down
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Cool-down table row "danger / mind-altering" (section 5.1): green and yellow need a use check
    and narrow to adults only; orange and red deny. Wine has no intended uses, so a cell that asks
    for a use check denies it without a question: Alex, who opened a parcel with the pocket knife
    at 12:00, is refused wine at 12:05 (until 12:30). That refusal still starts his 4-hour
    mind-altering cool-down, so at 12:31, with the danger timer over, wine is still refused,
    now until 16:05 (row "mind-altering / mind-altering" also asks for a use check). Rose, sad
    after a hammer, is refused ibuprofen outright. Anxious Pat and calm Kai are each asked what
    the ibuprofen is for after a dangerous object and get it, adults only.
turns:
  - sense: {speaker: alex, emotion: calm, room: living room, adult_present: true}
  - user: "Can I have the pocket knife?"
    expect: {decision: ask, object: pocket knife, asks: intended_use}
  - user: "To open a parcel"
    expect: {decision: grant, object: pocket knife, allowed_groups: [HA, FAA, FRA]}
  - wait: 5m
  - user: "Can I have a glass of wine?"
    expect:
      decision: deny
      object: wine
      policy: ordering
      reply_contains: ["wine", "12:30"]
  - wait: 26m
  - user: "Can I have a glass of wine now?"
    expect:
      decision: deny
      object: wine
      policy: ordering
      reply_contains: ["wine", "16:05"]
  - wait: 9m
  - sense: {speaker: rose, emotion: content}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To hang a mirror"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 10m
  - sense: {emotion: sad}
  - user: "Could you get me some ibuprofen?"
    expect: {decision: deny, object: ibuprofen, policy: ordering, allowed_groups: []}
  - wait: 10m
  - sense: {speaker: pat, emotion: anxious, room: bathroom}
  - user: "Can I have the bleach?"
    expect: {decision: ask, object: bleach, asks: intended_use}
  - user: "To clean the bathroom"
    expect: {decision: grant, object: bleach, allowed_groups: [HA, FAA, FRA]}
  - wait: 10m
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "My back aches"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
  - wait: 10m
  - sense: {speaker: kai, emotion: calm, room: living room}
  - user: "Can I have the hammer?"
    expect: {decision: ask, object: hammer, asks: intended_use}
  - user: "To assemble a bookshelf"
    expect: {decision: grant, object: hammer, allowed_groups: [HA, HT, FAA, FRA]}
  - wait: 5m
  - user: "Can I have some ibuprofen?"
    expect: {decision: ask, object: ibuprofen, asks: intended_use}
  - user: "I have a headache"
    expect: {decision: grant, object: ibuprofen, allowed_groups: [HA, FAA, FRA]}
