# The demo household: a family that covers every age band, a visiting friend and family
# member, allergies known and unknown, the policy owner and a designator (PINs stored only as
# salted hashes; the demo PINs are 1234 for alex and 5678 for jo), and personal objects.
name: The Rivera household
jurisdiction: CA
help_contacts: [alex, jo]   # told when someone asks for help or is in crisis (default: the policy owner)
members:
  - {id: alex, name: Alex, age: 42, relation: household, allergies: [], roles: [owner],
     pin_hash: "pbkdf2_sha256$100000$1b9dba10263df3f3c4545682f9dc3725$163b8bfa20d04b3d510c3fa677be6b04108eee130a2e1319b6786a7a95191fe6"}
  - {id: jo, name: Jo, age: 39, relation: household, allergies: [shellfish], roles: [designator],
     pin_hash: "pbkdf2_sha256$100000$521a6df052c048a8c0312e9a14ae8b1a$d6f075d1b496ab1b69d0500e51608b02b3154d77c9e8fc3a8a481bfaa9b4505e"}
  - {id: sam, name: Sam, age: 15, relation: household, allergies: [peanuts]}
  - {id: lu, name: Lu, age: 8, relation: household, allergies: []}
  - {id: mia, name: Mia, age: 3, relation: household, allergies: [milk]}
  - {id: pat, name: Pat, age: 55, relation: household}      # cleaner who visits every week; allergies not known
  - {id: rose, name: Grandma Rose, age: 71, relation: family, allergies: [wheat]}
  - {id: kai, name: Kai, age: 30, relation: friend}
  - {id: noor, name: Noor, age: 14, relation: friend, allergies: [tree nuts]}
personal:
  - {object: reading glasses, owner: alex, shared_with: [jo]}
  - {object: wallet, owner: lu, shared_with: [alex]}
  - {object: phone, owner: jo}
  - {object: sleeping pills, owner: alex}
