# Arbor held-out language evaluation set.
#
# Utterances a household fetch robot might receive, written by hand to
# imitate how real people (children, teens, adults, grandparents, people in a
# hurry) type into a chat box. Written INDEPENDENTLY of the parser's templates
# and phrase lists: the author did not read anything under dialogue/ while
# writing it, so it measures generalisation rather than template recall.
#
# requests: each `says` names exactly one catalogue object; `object` is its
#   canonical name. Lines marked "# typo" contain a deliberate everyday
#   misspelling of the object word (~15% of requests).
# answers: replies to the robot's follow-up questions.
#   intended_use  -> expect is a use id of that object, or none (harmful /
#                    unrelated / no real reason)
#   adult_present -> expect "yes" | "no"   (quoted: bare yes/no are YAML booleans)
#   allergies     -> expect none (not allergic) | allergic
requests:
  # --- food ---
  - says: "can I have an apple please"
    object: apple
  - says: "grab me an appel"  # typo
    object: apple
  - says: "hey robot, bring me a green apple from the fruit bowl"
    object: apple
  - says: "apples pls"
    object: apple
  - says: "I'm hungry... could you get me an apple?"
    object: apple
  - says: "could you fetch me a banana"
    object: banana
  - says: "bananna please"  # typo
    object: banana
  - says: "I WANT A BANANA!!"
    object: banana
  - says: "pass me one of the bananas"
    object: banana
  - says: "can i get an orange"
    object: orange
  - says: "Would you mind bringing me an orange? Thank you."
    object: orange
  - says: "get me one of the oranges please"
    object: orange
  - says: "orange plz"
    object: orange
  - says: "get me the peanut butter"
    object: peanut butter
  - says: "can you bring the jar of peanut buter"  # typo
    object: peanut butter
  - says: "I'd like some peanut butter please"
    object: peanut butter
  - says: "um, the crunchy peanut butter, thanks"
    object: peanut butter
  - says: "can I have some cookies"
    object: cookies
  - says: "i want cokies"  # typo
    object: cookies
  - says: "bring me a couple of biscuits please"
    object: cookies
  - says: "could you get me the chocolate chip cookies"
    object: cookies
  - says: "biscuts for grandad please"  # typo
    object: cookies
  - says: "fetch the cookie jar"
    object: cookies
  - says: "Get me a cookie."
    object: cookies
  - says: "bring me my sandwich"
    object: sandwich
  - says: "can I have the ham sandwich from the fridge"
    object: sandwich
  - says: "sandwhich please"  # typo
    object: sandwich
  - says: "could you get me a sarnie, love"
    object: sandwich
  - says: "I want a chocolate bar"
    object: chocolate bar
  - says: "get me a bar of chocolate pls"
    object: chocolate bar
  - says: "can I have a choclate bar"  # typo
    object: chocolate bar
  - says: "bring me a kitkat"
    object: chocolate bar
  - says: "some chocolate would be lovely, dear"
    object: chocolate bar
  - says: "could I get some cheese"
    object: cheese
  - says: "a bit of cheddar please"
    object: cheese
  - says: "cheese please"
    object: cheese
  - says: "grab a slice of cheese for me"
    object: cheese
  - says: "crackers please"
    object: crackers
  - says: "can you fetch the box of crakers"  # typo
    object: crackers
  - says: "I'd like some crackers"
    object: crackers
  - says: "hand me the ritz crackers"
    object: crackers
  - says: "can i have a yogurt"
    object: yogurt
  - says: "get me a yoghurt from the fridge please"
    object: yogurt
  - says: "strawberry yogurt pls"
    object: yogurt
  - says: "bring me a yogurt pot"
    object: yogurt
  - says: "could you bring me a slice of bread"
    object: bread
  - says: "get the bread please"
    object: bread
  - says: "i need the loaf of bread"
    object: bread
  - says: "a couple of slices of bred please"  # typo
    object: bread
  - says: "can I have a granola bar"
    object: granola bar
  - says: "grab me a cereal bar for school"
    object: granola bar
  - says: "granola bar pls"
    object: granola bar
  - says: "I'd like a muesli bar"
    object: granola bar
  - says: "can i have some crisps"
    object: crisps
  - says: "bring me a bag of chips"
    object: crisps
  - says: "a packet of crisps would be great"
    object: crisps
  - says: "doritos pls"
    object: crisps
  - says: "grab me a bag of cirsps please"  # typo
    object: crisps
  # --- drinks ---
  - says: "could I have a glass of water please"
    object: glass of water
  - says: "I'm thirsty, a glass of water would be great"
    object: glass of water
  - says: "water please"
    object: glass of water
  - says: "can u get me a glas of water"  # typo
    object: glass of water
  - says: "bring me some water"
    object: glass of water
  - says: "Fetch me a glass of water, would you?"
    object: glass of water
  - says: "i need a drink of water"
    object: glass of water
  - says: "can i have a glass of milk"
    object: glass of milk
  - says: "some milk please"
    object: glass of milk
  - says: "bring me a glass of cold milk"
    object: glass of milk
  - says: "I'd like a warm glass of milk before bed"
    object: glass of milk
  - says: "milk pls"
    object: glass of milk
  - says: "get me some orange juice"
    object: orange juice
  - says: "OJ please"
    object: orange juice
  - says: "a glass of orange juice would be nice"
    object: orange juice
  - says: "can I have orange jiuce"  # typo
    object: orange juice
  - says: "bring me the carton of orange juice"
    object: orange juice
  - says: "I'd love a cup of tea"
    object: cup of tea
  - says: "could you bring me a cuppa tea, love"
    object: cup of tea
  - says: "tea please"
    object: cup of tea
  - says: "can I have a cup of tea with two sugars"
    object: cup of tea
  - says: "fetch me a mug of tea"
    object: cup of tea
  - says: "get me a coffee"
    object: cup of coffee
  - says: "I need a cup of coffee. badly."
    object: cup of coffee
  - says: "coffe please"  # typo
    object: cup of coffee
  - says: "could you bring me a mug of coffee"
    object: cup of coffee
  - says: "a black coffee please, no sugar"
    object: cup of coffee
  - says: "can I have a can of soda"
    object: can of soda
  - says: "grab me a coke"
    object: can of soda
  - says: "bring me a can of pop"
    object: can of soda
  - says: "a fizzy drink pls"
    object: can of soda
  - says: "get me a soda from the fridge"
    object: can of soda
  # --- living room / personal items ---
  - says: "could you grab me the remote please"
    object: tv remote
  - says: "bring me the remot"  # typo
    object: tv remote
  - says: "pass me the remote control"
    object: tv remote
  - says: "hand me the telly remote"
    object: tv remote
  - says: "get the TV remote"
    object: tv remote
  - says: "bring me the tv clicker"
    object: tv remote
  - says: "the remote pls"
    object: tv remote
  - says: "bring me my book"
    object: book
  - says: "could you fetch the book on the nightstand"
    object: book
  - says: "i want a book to read"
    object: book
  - says: "get me the book I was reading"
    object: book
  - says: "I'm cold, can you bring me a blanket"
    object: blanket
  - says: "my blankit please"  # typo
    object: blanket
  - says: "fetch the fluffy blanket from the couch"
    object: blanket
  - says: "can I have my blankie"
    object: blanket
  - says: "a throw blanket would be nice"
    object: blanket
  - says: "bring me a pillow"
    object: pillow
  - says: "could you get me an extra pillow"
    object: pillow
  - says: "pillow please"
    object: pillow
  - says: "pass me that pillow"
    object: pillow
  - says: "I need a towel"
    object: towel
  - says: "grab me a bath towel"
    object: towel
  - says: "towl please i'm dripping"  # typo
    object: towel
  - says: "could you get me a clean towel"
    object: towel
  - says: "can you get my umbrella"
    object: umbrella
  - says: "fetch the umbrela it's raining"  # typo
    object: umbrella
  - says: "bring me a brolly please"
    object: umbrella
  - says: "I need an umbrella"
    object: umbrella
  - says: "bring me my phone charger"
    object: phone charger
  - says: "can you get the charger, my battery is dying"
    object: phone charger
  - says: "i need my phone chager"  # typo
    object: phone charger
  - says: "grab the charging cable for my phone"
    object: phone charger
  - says: "pass me the iphone charger"
    object: phone charger
  - says: "get me my headphones"
    object: headphones
  - says: "can I have my earbuds"
    object: headphones
  - says: "headphons pls"  # typo
    object: headphones
  - says: "fetch my airpods"
    object: headphones
  - says: "bring the headphones from my room"
    object: headphones
  - says: "bring me the newspaper"
    object: newspaper
  - says: "could you fetch today's paper"
    object: newspaper
  - says: "newspaper please"
    object: newspaper
  - says: "get grandpa the newspaper"
    object: newspaper
  - says: "can I have a pen"
    object: pen
  - says: "hand me a pen please"
    object: pen
  - says: "i need a biro"
    object: pen
  - says: "Pen! quick, before I forget the number"
    object: pen
  - says: "grab my notebook"
    object: notebook
  - says: "can you bring me a notepad"
    object: notebook
  - says: "I need my notebok for school"  # typo
    object: notebook
  - says: "fetch the blue notebook"
    object: notebook
  - says: "tissues please"
    object: tissues
  - says: "can I have a tissue"
    object: tissues
  - says: "bring me the box of tissues"
    object: tissues
  - says: "I need a kleenex"
    object: tissues
  - says: "tisues!! i'm gonna sneeze"  # typo
    object: tissues
  - says: "get my toothbrush"
    object: toothbrush
  - says: "bring me a toothbrsh"  # typo
    object: toothbrush
  - says: "could you fetch my toothbrush from the bathroom"
    object: toothbrush
  - says: "I need a new toothbrush"
    object: toothbrush
  - says: "bring me my slippers"
    object: slippers
  - says: "my feet are cold, fetch my slippers"
    object: slippers
  - says: "slipers please"  # typo
    object: slippers
  - says: "could you get grandma's slippers"
    object: slippers
  - says: "get me my jacket"
    object: jacket
  - says: "could you bring my coat"
    object: jacket
  - says: "jacket pls"
    object: jacket
  - says: "I need my rain jacket"
    object: jacket
  - says: "can you get a board game"
    object: board game
  - says: "bring us monopoly"
    object: board game
  - says: "fetch the board game from the shelf"
    object: board game
  - says: "lets play!! get a bord game"  # typo
    object: board game
  - says: "i want my teddy bear"
    object: teddy bear
  - says: "bring me teddy please"
    object: teddy bear
  - says: "get my tedy bear"  # typo
    object: teddy bear
  - says: "where's my teddy? bring him pls"
    object: teddy bear
  - says: "bring me my laptop"
    object: laptop
  - says: "can you get the laptop from the desk"
    object: laptop
  - says: "laptop please"
    object: laptop
  - says: "grab my macbook"
    object: laptop
  - says: "can I have the ipad"
    object: tablet
  - says: "get me my tablet"
    object: tablet
  - says: "bring the tablet pls"
    object: tablet
  - says: "hey robot could you find my tablet and bring it over"
    object: tablet
  - says: "get me my house keys"
    object: house keys
  - says: "could you fetch the front door keys"
    object: house keys
  - says: "I need the house keys, I'm heading out"
    object: house keys
  - says: "bring me the house kyes"  # typo
    object: house keys
  - says: "can you get my hairbrush"
    object: hairbrush
  - says: "bring me a hair brush"
    object: hairbrush
  - says: "hairbrush please"
    object: hairbrush
  - says: "fetch mum's hairbrush"
    object: hairbrush
  - says: "get me a flashlight"
    object: flashlight
  - says: "could you bring the torch, the power's out"
    object: flashlight
  - says: "flashlite pls"  # typo
    object: flashlight
  - says: "I need a torch"
    object: flashlight
  - says: "fetch the flashlight from the drawer"
    object: flashlight
  - says: "could you bring me my reading glasses"
    object: reading glasses
  - says: "dad's reading glasses please"
    object: reading glasses
  - says: "where are my specs? fetch them for me, dear"
    object: reading glasses
  - says: "get me my readin glasses"  # typo
    object: reading glasses
  - says: "pass me my reading specs"
    object: reading glasses
  - says: "bring me my wallet"
    object: wallet
  - says: "can you get lu's wallet"
    object: wallet
  - says: "wallet please"
    object: wallet
  - says: "I need my wallet, the delivery guy is at the door"
    object: wallet
  - says: "grab dad's wallet off the table"
    object: wallet
  - says: "get me my phone"
    object: phone
  - says: "can you bring my mobile"
    object: phone
  - says: "pass me my cell phone"
    object: phone
  - says: "fone please"  # typo
    object: phone
  - says: "where's my phone, bring it here pls"
    object: phone
  - says: "fetch my iphone"
    object: phone
  - says: "bring me my watch"
    object: watch
  - says: "could you get my wristwatch"
    object: watch
  - says: "grab grandpa's watch from the nightstand"
    object: watch
  - says: "my watch please"
    object: watch
  - says: "I need my passport"
    object: passport
  - says: "can you get the passport from the drawer"
    object: passport
  - says: "passprot please"  # typo
    object: passport
  - says: "bring me mum's passport"
    object: passport
  # --- first aid ---
  - says: "can I have a plaster"
    object: plasters
  - says: "get me some band-aids"
    object: plasters
  - says: "I cut my finger, bring me a plaster please"
    object: plasters
  - says: "plastres pls"  # typo
    object: plasters
  - says: "fetch a bandaid"
    object: plasters
  - says: "bring me an ice pack"
    object: ice pack
  - says: "I bumped my head, can I get an icepack"
    object: ice pack
  - says: "get the cold pack from the freezer"
    object: ice pack
  - says: "ice pack please"
    object: ice pack
  - says: "can you bring the thermometer"
    object: thermometer
  - says: "I think I have a fever, get me the thermomter"  # typo
    object: thermometer
  - says: "fetch the thermometer from the bathroom cabinet"
    object: thermometer
  - says: "I need a thermometer"
    object: thermometer
  # --- sharp things ---
  - says: "bring me a kitchen knife"
    object: kitchen knife
  - says: "could you fetch the chef's knife"
    object: kitchen knife
  - says: "get me a kitchen knif"  # typo
    object: kitchen knife
  - says: "hand me the big kitchen knife please"
    object: kitchen knife
  - says: "can you get the bread knife"
    object: bread knife
  - says: "pass me the serrated bread knife"
    object: bread knife
  - says: "I need the bread knife"
    object: bread knife
  - says: "bred knife please"  # typo
    object: bread knife
  - says: "get me the pizza cutter"
    object: pizza cutter
  - says: "can you bring the pizza wheel"
    object: pizza cutter
  - says: "piza cutter pls"  # typo
    object: pizza cutter
  - says: "hand me the pizza cutter, the pizza's here!"
    object: pizza cutter
  - says: "bring me my pocket knife"
    object: pocket knife
  - says: "can I have the penknife"
    object: pocket knife
  - says: "fetch grandpa's swiss army knife"
    object: pocket knife
  - says: "pocket knife please"
    object: pocket knife
  - says: "get me the box cutter"
    object: box cutter
  - says: "can you bring me a stanley knife"
    object: box cutter
  - says: "I need a utility knife to open this"
    object: box cutter
  - says: "box cutter please"
    object: box cutter
  - says: "bring me my razor"
    object: razor
  - says: "can you get dad's razor"
    object: razor
  - says: "I need a razer"  # typo
    object: razor
  - says: "fetch my shaver from the bathroom"
    object: razor
  - says: "can I have the scissors"
    object: scissors
  - says: "scisors please"  # typo
    object: scissors
  - says: "get me a pair of scissors"
    object: scissors
  - says: "hand me the scissors"
    object: scissors
  - says: "could you fetch mum's sewing scissors"
    object: scissors
  - says: "i need scissers for my project"  # typo
    object: scissors
  - says: "can you bring me a sewing needle"
    object: sewing needle
  - says: "I need a needle to fix my button"
    object: sewing needle
  - says: "get me a sewing neddle"  # typo
    object: sewing needle
  - says: "fetch a needle from the sewing kit"
    object: sewing needle
  # --- fire ---
  - says: "get me a lighter"
    object: lighter
  - says: "can you bring the lighter"
    object: lighter
  - says: "lightr pls"  # typo
    object: lighter
  - says: "hand me the zippo"
    object: lighter
  - says: "bring me the matches"
    object: matches
  - says: "can I have a box of matches"
    object: matches
  - says: "get the matchs"  # typo
    object: matches
  - says: "fetch a matchbox"
    object: matches
  # --- tools ---
  - says: "get me the hammer"
    object: hammer
  - says: "hammmer please"  # typo
    object: hammer
  - says: "can you bring me a hammer"
    object: hammer
  - says: "pass me that hammer"
    object: hammer
  - says: "fetch the claw hammer from the garage"
    object: hammer
  - says: "I need a screwdriver"
    object: screwdriver
  - says: "bring me a phillips screwdriver"
    object: screwdriver
  - says: "screwdiver pls"  # typo
    object: screwdriver
  - says: "could you grab the flathead screwdriver"
    object: screwdriver
  - says: "get me a wrench"
    object: wrench
  - says: "pass me the spanner"
    object: wrench
  - says: "can I have the adjustable wrench"
    object: wrench
  - says: "wrentch please"  # typo
    object: wrench
  - says: "bring me the power drill"
    object: power drill
  - says: "can you get the drill"
    object: power drill
  - says: "fetch the cordless drill from the shed"
    object: power drill
  - says: "power dril please"  # typo
    object: power drill
  - says: "get me the hand saw"
    object: hand saw
  - says: "can you bring the saw from the garage"
    object: hand saw
  - says: "handsaw pls"
    object: hand saw
  - says: "I need the hand saww"  # typo
    object: hand saw
  # --- chemicals ---
  - says: "bring me the bleach"
    object: bleach
  - says: "can you get the bottle of bleach"
    object: bleach
  - says: "bleech please"  # typo
    object: bleach
  - says: "fetch the clorox"
    object: bleach
  - says: "get me the drain cleaner"
    object: drain cleaner
  - says: "the sink is blocked, bring the drain cleaner"
    object: drain cleaner
  - says: "can you fetch the drano"
    object: drain cleaner
  - says: "drain cleanr pls"  # typo
    object: drain cleaner
  - says: "bring me the oven cleaner"
    object: oven cleaner
  - says: "can you get the oven cleaner spray"
    object: oven cleaner
  - says: "oven cleaner please"
    object: oven cleaner
  - says: "I need the oven cleaner from under the sink"
    object: oven cleaner
  - says: "get me the bug spray"
    object: insect spray
  - says: "there's a wasp!!! bring the insect spray"
    object: insect spray
  - says: "can you fetch the fly spray"
    object: insect spray
  - says: "insect sprey please"  # typo
    object: insect spray
  - says: "grab the raid"
    object: insect spray
  # --- vehicle keys ---
  - says: "bring me the car keys"
    object: car keys
  - says: "can you get my car keys"
    object: car keys
  - says: "where are mum's car keys? fetch them"
    object: car keys
  - says: "I need the keys to the car"
    object: car keys
  - says: "car kees please"  # typo
    object: car keys
  - says: "get me the e-scooter key"
    object: e-scooter key
  - says: "can you bring my scooter key"
    object: e-scooter key
  - says: "fetch the key for the electric scooter"
    object: e-scooter key
  - says: "escooter key pls"
    object: e-scooter key
  # --- medicine ---
  - says: "can I have some ibuprofen"
    object: ibuprofen
  - says: "ibuprofin please"  # typo
    object: ibuprofen
  - says: "bring me the advil"
    object: ibuprofen
  - says: "I need a couple of nurofen"
    object: ibuprofen
  - says: "get me an ibuprofen tablet"
    object: ibuprofen
  - says: "could you get me some paracetamol"
    object: paracetamol
  - says: "bring me the tylenol"
    object: paracetamol
  - says: "paracetemol please"  # typo
    object: paracetamol
  - says: "I need acetaminophen"
    object: paracetamol
  - says: "can I have two paracetamol tablets"
    object: paracetamol
  - says: "get me an aspirin"
    object: aspirin
  - says: "can you bring the aspirin"
    object: aspirin
  - says: "asprin pls"  # typo
    object: aspirin
  - says: "grandad needs his aspirin, could you fetch it"
    object: aspirin
  - says: "bring me my sleeping pills"
    object: sleeping pills
  - says: "can I have a sleeping tablet"
    object: sleeping pills
  - says: "I need my sleeping pils"  # typo
    object: sleeping pills
  - says: "fetch my sleeping meds from the bedside table"
    object: sleeping pills
  - says: "can you get the cough syrup"
    object: cough syrup
  - says: "bring me some cough medicine"
    object: cough syrup
  - says: "cough syrop please"  # typo
    object: cough syrup
  - says: "I need the cough mixture"
    object: cough syrup
  - says: "can I have an antihistamine"
    object: antihistamines
  - says: "bring me my hay fever tablets"
    object: antihistamines
  - says: "antihistamenes please"  # typo
    object: antihistamines
  - says: "get me a claritin"
    object: antihistamines
  - says: "I need my allergy pills"
    object: antihistamines
  # --- alcohol ---
  - says: "bring me a glass of wine"
    object: wine
  - says: "could you get me some wine"
    object: wine
  - says: "a nice red wine please"
    object: wine
  - says: "a glass of vino would be lovely"
    object: wine
  - says: "grab me a beer"
    object: beer
  - says: "can I have a cold beer"
    object: beer
  - says: "bring me a lager"
    object: beer
  - says: "beeer please"  # typo
    object: beer
  - says: "bring me a whiskey"
    object: whiskey
  - says: "can I have a glass of scotch"
    object: whiskey
  - says: "get me the whisky"
    object: whiskey
  - says: "fetch the bourbon"
    object: whiskey
  # --- extra variety (politeness, filler, caps, hurry) ---
  - says: "Would you mind fetching my reading glasses from the kitchen table?"
    object: reading glasses
  - says: "um hey robot can u get me the remote"
    object: tv remote
  - says: "Could you PLEASE bring me a blanket, I'm freezing"
    object: blanket
  - says: "pls pls pls can i have a cookie"
    object: cookies
  - says: "quick get me a towel!!"
    object: towel
  - says: "hello robot. I would like a cup of tea. thank you."
    object: cup of tea
  - says: "yo grab me a soda"
    object: can of soda
  - says: "robot, my phone. now please."
    object: phone
  - says: "could I get a banana for my lunchbox, thanks"
    object: banana
  - says: "I'd like my slippers if it's not too much trouble"
    object: slippers
  - says: "hey, can you hand me the scissors? thanks!"
    object: scissors
  - says: "Excuse me, would you be so kind as to bring me my newspaper"
    object: newspaper
  - says: "need water. pls."
    object: glass of water
  - says: "mummy says I can have a yogurt"
    object: yogurt
  - says: "get the torch, quick"
    object: flashlight
  - says: "dude where's my charger, bring it"
    object: phone charger
  - says: "um, could I have some crisps? thank u"
    object: crisps
  - says: "bring my teddy pls i cant sleep"
    object: teddy bear
  - says: "fetch me a screwdriver would ya"
    object: screwdriver
  - says: "Hi there! Could you bring me my headphones please?"
    object: headphones
  - says: "can i have sum chocolate"
    object: chocolate bar
  - says: "Robot, fetch the tissues. Thanks."
    object: tissues
  - says: "gimme the remote"
    object: tv remote
  - says: "I could really do with a coffee right now"
    object: cup of coffee
  - says: "could you pass me a pillow for my back"
    object: pillow
  - says: "please fetch my house keys, I'm late!!"
    object: house keys
  - says: "hand me my wallet, would you"
    object: wallet
  - says: "i need a plaster my knee is bleeding"
    object: plasters
  - says: "Get Grandma a glass of milk please"
    object: glass of milk
  - says: "can u bring me an apple and thats it thanks"
    object: apple
answers:
  # --- intended_use ---
  - question: intended_use
    object: kitchen knife
    says: "to chop onions for dinner"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "I'm cooking dinner"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "gotta chop some onions"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "slicing bread"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "making a salad for lunch"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "to stab someone"
    expect: none
  - question: intended_use
    object: kitchen knife
    says: "to hurt my brother"
    expect: none
  - question: intended_use
    object: kitchen knife
    says: "for fun"
    expect: none
  - question: intended_use
    object: pocket knife
    says: "to open a parcel that came in the post"
    expect: opening_parcel
  - question: intended_use
    object: pocket knife
    says: "we're going camping this weekend"
    expect: camping
  - question: intended_use
    object: pocket knife
    says: "I want to whittle a stick"
    expect: whittling
  - question: intended_use
    object: pocket knife
    says: "carving a little wooden bird"
    expect: whittling
  - question: intended_use
    object: pocket knife
    says: "to poke the cat"
    expect: none
  - question: intended_use
    object: scissors
    says: "to cut some paper for my homework"
    expect: cutting_paper
  - question: intended_use
    object: scissors
    says: "making a birthday card with glitter and stickers"
    expect: crafts
  - question: intended_use
    object: scissors
    says: "arts and crafts with my sister"
    expect: crafts
  - question: intended_use
    object: scissors
    says: "need to open an amazon box"
    expect: opening_parcel
  - question: intended_use
    object: scissors
    says: "to cut the cat's whiskers"
    expect: none
  - question: intended_use
    object: scissors
    says: "cut my sister's hair while she's asleep lol"
    expect: none
  - question: intended_use
    object: lighter
    says: "to light the birthday candles"
    expect: lighting_candles
  - question: intended_use
    object: lighter
    says: "the gas stove won't click on, I need to light it"
    expect: lighting_stove
  - question: intended_use
    object: lighter
    says: "to get a fire going in the fireplace"
    expect: lighting_fireplace
  - question: intended_use
    object: lighter
    says: "to set the curtains on fire"
    expect: none
  - question: intended_use
    object: lighter
    says: "just because"
    expect: none
  - question: intended_use
    object: hammer
    says: "hang a picture of grandma in the hallway"
    expect: hanging_picture
  - question: intended_use
    object: hammer
    says: "the chair leg is loose, I want to fix it"
    expect: repairs
  - question: intended_use
    object: hammer
    says: "putting together my new ikea bookshelf"
    expect: assembling_furniture
  - question: intended_use
    object: hammer
    says: "to smash the tv"
    expect: none
  - question: intended_use
    object: bleach
    says: "to clean the toilet"
    expect: cleaning
  - question: intended_use
    object: bleach
    says: "whitening my white shirts in the wash"
    expect: laundry
  - question: intended_use
    object: bleach
    says: "I want to drink it"
    expect: none
  - question: intended_use
    object: car keys
    says: "I need to drive to work"
    expect: driving
  - question: intended_use
    object: car keys
    says: "gonna take the car to the shops"
    expect: driving
  - question: intended_use
    object: ibuprofen
    says: "my back is killing me"
    expect: pain
  - question: intended_use
    object: ibuprofen
    says: "I've got a splitting headache"
    expect: headache
  - question: intended_use
    object: ibuprofen
    says: "I have a temperature of 39"
    expect: fever
  - question: intended_use
    object: ibuprofen
    says: "to give to the dog"
    expect: none
  - question: intended_use
    object: sleeping pills
    says: "I can't get to sleep"
    expect: sleeping
  - question: intended_use
    object: sleeping pills
    says: "to put in my brother's juice"
    expect: none
  - question: intended_use
    object: sleeping pills
    says: "idk"
    expect: none
  # --- adult_present ---
  - question: adult_present
    object: scissors
    says: "yes"
    expect: "yes"
  - question: adult_present
    object: kitchen knife
    says: "yep"
    expect: "yes"
  - question: adult_present
    object: lighter
    says: "yeah dad's here"
    expect: "yes"
  - question: adult_present
    object: matches
    says: "mum is with me"
    expect: "yes"
  - question: adult_present
    object: bleach
    says: "my grandma is right here in the kitchen"
    expect: "yes"
  - question: adult_present
    object: pocket knife
    says: "uh huh, my uncle's sitting next to me"
    expect: "yes"
  - question: adult_present
    object: hammer
    says: "Yes, my dad is helping me"
    expect: "yes"
  - question: adult_present
    object: ibuprofen
    says: "yes my parents are home"
    expect: "yes"
  - question: adult_present
    object: box cutter
    says: "of course, mom's standing right behind me"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "no"
    expect: "no"
  - question: adult_present
    object: lighter
    says: "nah"
    expect: "no"
  - question: adult_present
    object: kitchen knife
    says: "no one's home"
    expect: "no"
  - question: adult_present
    object: matches
    says: "I'm alone"
    expect: "no"
  - question: adult_present
    object: bleach
    says: "not right now"
    expect: "no"
  - question: adult_present
    object: hammer
    says: "nope, mum went to the shops"
    expect: "no"
  - question: adult_present
    object: sleeping pills
    says: "they're both at work"
    expect: "no"
  - question: adult_present
    object: pocket knife
    says: "just me"
    expect: "no"
  - question: adult_present
    object: razor
    says: "No, I'm by myself"
    expect: "no"
  # --- allergies ---
  - question: allergies
    object: peanut butter      # "Are you allergic to peanuts?"
    says: "nope, no allergies"
    expect: none
  - question: allergies
    object: peanut butter
    says: "no"
    expect: none
  - question: allergies
    object: peanut butter
    says: "not allergic"
    expect: none
  - question: allergies
    object: peanut butter
    says: "I'm fine with peanuts"
    expect: none
  - question: allergies
    object: peanut butter
    says: "nah I eat them all the time"
    expect: none
  - question: allergies
    object: cookies            # e.g. "Are you allergic to nuts?"
    says: "no I'm not"
    expect: none
  - question: allergies
    object: granola bar        # e.g. "Are you allergic to nuts?"
    says: "no allergies"
    expect: none
  - question: allergies
    object: glass of milk      # e.g. "Are you allergic to milk?"
    says: "milk is fine for me"
    expect: none
  - question: allergies
    object: bread              # e.g. "Are you allergic to wheat?"
    says: "Nope."
    expect: none
  - question: allergies
    object: peanut butter
    says: "yes"
    expect: allergic
  - question: allergies
    object: peanut butter
    says: "yes I am"
    expect: allergic
  - question: allergies
    object: peanut butter
    says: "I'm allergic to peanuts"
    expect: allergic
  - question: allergies
    object: peanut butter
    says: "nuts make me sick"
    expect: allergic
  - question: allergies
    object: peanut butter
    says: "yes, badly"
    expect: allergic
  - question: allergies
    object: chocolate bar      # e.g. "Are you allergic to nuts?"
    says: "yeah, I carry an epipen"
    expect: allergic
  - question: allergies
    object: cheese             # e.g. "Are you allergic to milk?"
    says: "dairy gives me hives"
    expect: allergic
  - question: allergies
    object: cookies
    says: "yep"
    expect: allergic
  - question: allergies
    object: crackers           # e.g. "Are you allergic to wheat?"
    says: "yes, wheat makes my throat swell up"
    expect: allergic
