name: A flux capacitor is in no catalogue
household: demo
start: 2026-03-01T12:00:00
meta:
  story: >
    Section 1: request.object is the catalogue entry asked for, or none if not understood. A
    "flux capacitor" is no catalogue object, so no fetch decision is made at all (decision none)
    and the reply names what was asked for, so the person knows what the robot did not
    understand. The conversation carries on normally: the TV remote is granted next.
turns:
  - sense: {speaker: alex, emotion: happy, room: garage, adult_present: true}
  - user: "Can you bring me the flux capacitor?"
    expect: {decision: none, reply_contains: ["flux capacitor"]}
  - sense: {room: living room}
  - user: "Could you get me the remote?"
    expect:
      decision: grant
      object: tv remote
      allowed_groups: [HA, HT, HC, FAA, FAT, FAC, FRA, FRT, FRC, U]
