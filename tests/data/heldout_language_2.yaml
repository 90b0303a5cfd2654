# Arbor held-out language evaluation set #2.
# Written independently on 2026-12-13 by a helper session (an AI assistant), without
# reading the parser (dialogue/), the tests, the transcripts or the first held-out set;
# only canonical object names and intended-use ids were taken from profiles/catalogue.yaml.
# NOT to be used for tuning the parser: evaluation only.
requests:
  - says: "can i have a apple"
    object: apple
  - says: "grab me an aple from the fruit bowl"
    object: apple        # typo
  - says: "i could really go for an apple rn"
    object: apple
  - says: "Would you mind bringing me an apple, dear?"
    object: apple
  - says: "you bring one apple for me"
    object: apple
  - says: "banana pls"
    object: banana
  - says: "can u get me a bananna"
    object: banana        # typo
  - says: "Could you bring me a banana from the kitchen, please?"
    object: banana
  - says: "mummy said i can have a banana"
    object: banana
  - says: "can I have an orange please"
    object: orange
  - says: "i want a orang"
    object: orange        # typo
  - says: "get me an orange from the fruit bowl"
    object: orange
  - says: "Would you fetch me an orange, please?"
    object: orange
  - says: "where's the peanut butter"
    object: peanut butter
  - says: "bring the peanutbutter jar"
    object: peanut butter        # typo
  - says: "can you get the jar of peanut butter"
    object: peanut butter
  - says: "can i have a cooky pleeease"
    object: cookies        # typo
  - says: "Could I trouble you for a couple of biscuits?"
    object: cookies
  - says: "gimme cookies"
    object: cookies
  - says: "bring me a cookie from the jar"
    object: cookies
  - says: "Could you bring me my sandwich from the fridge?"
    object: sandwich
  - says: "i want my sammich"
    object: sandwich        # typo
  - says: "where's my sarnie"
    object: sandwich
  - says: "you bring sandwich for me please"
    object: sandwich
  - says: "can I have a chocolate bar"
    object: chocolate bar
  - says: "get me a choccy bar"
    object: chocolate bar
  - says: "I'm craving a bar of chocolate, could you find me one"
    object: chocolate bar
  - says: "chocolat bar pls"
    object: chocolate bar        # typo
  - says: "Bring me some cheese please"
    object: cheese
  - says: "a bit of cheddar would be lovely"
    object: cheese
  - says: "where is the cheese"
    object: cheese
  - says: "could you get me some crackers"
    object: crackers
  - says: "crakers please"
    object: crackers        # typo
  - says: "A few cream crackers would be nice, love"
    object: crackers
  - says: "pass me the crackers"
    object: crackers
  - says: "can i have a yoghurt"
    object: yogurt
  - says: "yogurt pls"
    object: yogurt
  - says: "get me a yogert from the fridge"
    object: yogurt        # typo
  - says: "You bring me yogurt, thank you"
    object: yogurt
  - says: "Could you fetch the bread?"
    object: bread
  - says: "grab me a slice of bread"
    object: bread
  - says: "i need a loaf of bread"
    object: bread
  - says: "bred please"
    object: bread        # typo
  - says: "can i have a granola bar for school"
    object: granola bar
  - says: "grab me a granola bar"
    object: granola bar
  - says: "where are the granola bars"
    object: granola bar
  - says: "granolla bar pls"
    object: granola bar        # typo
  - says: "chuck us a muesli bar"
    object: granola bar
  - says: "can I have some crisps"
    object: crisps
  - says: "grab me a bag of chips"
    object: crisps
  - says: "packet of crisps, ta"
    object: crisps
  - says: "please bring glass water for me"
    object: glass of water
  - says: "Could I have a glass of water?"
    object: glass of water
  - says: "im so thirsty, some water would be amazing"
    object: glass of water
  - says: "glas of watter pls"
    object: glass of water        # typo
  - says: "get me some water"
    object: glass of water
  - says: "can i have some milk"
    object: glass of milk
  - says: "Could you pour me a glass of milk?"
    object: glass of milk
  - says: "warm milk before bed would be nice"
    object: glass of milk
  - says: "can i have some orange juice"
    object: orange juice
  - says: "get me an OJ"
    object: orange juice
  - says: "orange juce please"
    object: orange juice        # typo
  - says: "Some fresh orange juice would be lovely with breakfast."
    object: orange juice
  - says: "Put the kettle on and bring me a cuppa"
    object: cup of tea
  - says: "Could you bring me a cup of tea, love?"
    object: cup of tea
  - says: "you make me tea please"
    object: cup of tea
  - says: "I'd murder a cup of tea right now"
    object: cup of tea
  - says: "i need coffee asap"
    object: cup of coffee
  - says: "can you bring me a coffee"
    object: cup of coffee
  - says: "coffe please"
    object: cup of coffee        # typo
  - says: "I'd love a flat white"
    object: cup of coffee
  - says: "Could you possibly fetch me a cup of coffee, dear?"
    object: cup of coffee
  - says: "grab me a soda"
    object: can of soda
  - says: "can I have a can of coke"
    object: can of soda
  - says: "bring us a can of pop"
    object: can of soda
  - says: "I'd love a cold can of lemonade"
    object: can of soda
  - says: "where's the remote"
    object: tv remote
  - says: "pass me the clicker"
    object: tv remote
  - says: "can u find the tv remot"
    object: tv remote        # typo
  - says: "Would you bring me the television remote control"
    object: tv remote
  - says: "where is the telly remote"
    object: tv remote
  - says: "can you bring my book from the bedroom"
    object: book
  - says: "I'd like my novel, please, it's on the nightstand"
    object: book
  - says: "bring my storybook"
    object: book
  - says: "where did i leave my book"
    object: book
  - says: "brr it's cold in here, could you grab me a blanket"
    object: blanket
  - says: "bring me my blankie"
    object: blanket
  - says: "can I have the throw blanket from the sofa"
    object: blanket
  - says: "blankit please"
    object: blanket        # typo
  - says: "Would you be a dear and fetch the blanket"
    object: blanket
  - says: "can u get me a pillow"
    object: pillow
  - says: "pilow pls"
    object: pillow        # typo
  - says: "My neck is stiff, could you fetch me another pillow?"
    object: pillow
  - says: "you bring pillow, I want lie down"
    object: pillow
  - says: "can you bring me a towel, I'm in the bathroom"
    object: towel
  - says: "grab me a towel from the airing cupboard"
    object: towel
  - says: "chuck us a towel, mate"
    object: towel
  - says: "it's pouring, where's my umbrella"
    object: umbrella
  - says: "fetch the brolly would you"
    object: umbrella
  - says: "umbrela pls"
    object: umbrella        # typo
  - says: "you give me umbrella, it is rain"
    object: umbrella
  - says: "where's my charger"
    object: phone charger
  - says: "can u get the phone chargr"
    object: phone charger        # typo
  - says: "Could you fetch my mobile charger from the kitchen?"
    object: phone charger
  - says: "pls bring iphone charger"
    object: phone charger
  - says: "i need my phone charger like now"
    object: phone charger
  - says: "grab my headphones pls"
    object: headphones
  - says: "where are my earbuds"
    object: headphones
  - says: "Could you please bring me my headphones, dear?"
    object: headphones
  - says: "yo where my headphones at"
    object: headphones
  - says: "Would you fetch the morning paper"
    object: newspaper
  - says: "bring me the newspaper"
    object: newspaper
  - says: "where's today's newspapper"
    object: newspaper        # typo
  - says: "I should like to read the newspaper, if you'd be so kind"
    object: newspaper
  - says: "can I borrow a pen"
    object: pen
  - says: "i need a biro"
    object: pen
  - says: "I need something to write with, a pen would do"
    object: pen
  - says: "pen pls"
    object: pen
  - says: "where's my notebook"
    object: notebook
  - says: "bring me my notebok"
    object: notebook        # typo
  - says: "Could you bring me the notepad from the desk?"
    object: notebook
  - says: "can i have my notebook for homework"
    object: notebook
  - says: "i need a tissue, my nose is running"
    object: tissues
  - says: "pass the kleenex"
    object: tissues
  - says: "you bring me tissue for my nose"
    object: tissues
  - says: "Could you hand me the box of tissues?"
    object: tissues
  - says: "where's my toothbrush"
    object: toothbrush
  - says: "can you get my tooth brush"
    object: toothbrush
  - says: "tootbrush pls"
    object: toothbrush        # typo
  - says: "Be a dear and fetch my toothbrush from the bathroom"
    object: toothbrush
  - says: "my feet are cold, bring my slippers"
    object: slippers
  - says: "where r my slipers"
    object: slippers        # typo
  - says: "Could you fetch my slippers, please?"
    object: slippers
  - says: "me want slippers"
    object: slippers
  - says: "grab my jacket, we're going out"
    object: jacket
  - says: "where's my jacket"
    object: jacket
  - says: "Would you fetch my jacket from the hallway?"
    object: jacket
  - says: "can you get my rain jacket"
    object: jacket
  - says: "can we play a board game? bring one"
    object: board game
  - says: "Get Monopoly out of the cupboard"
    object: board game
  - says: "bord game pls"
    object: board game        # typo
  - says: "let's play a boardgame, go get it"
    object: board game
  - says: "i want my teddy"
    object: teddy bear
  - says: "where's teddy bear"
    object: teddy bear
  - says: "can u get my teddybear"
    object: teddy bear
  - says: "tedy bear plz"
    object: teddy bear        # typo
  - says: "bring me my laptop"
    object: laptop
  - says: "where's my laptop, I need it for work"
    object: laptop
  - says: "lap top please"
    object: laptop
  - says: "can you fetch my labtop"
    object: laptop        # typo
  - says: "grab my macbook"
    object: laptop
  - says: "where's my ipad"
    object: tablet
  - says: "can i have the tablet to play games"
    object: tablet
  - says: "bring me the tablit so i can play my game"
    object: tablet        # typo
  - says: "Could you fetch the tablet from the sofa?"
    object: tablet
  - says: "where are my house keys"
    object: house keys
  - says: "can you get my front door keys"
    object: house keys
  - says: "Could you fetch my house key from the hook?"
    object: house keys
  - says: "bring me my hairbrush"
    object: hairbrush
  - says: "where's my hair brush"
    object: hairbrush
  - says: "can i have a brush for my hair"
    object: hairbrush
  - says: "the power's out, where's the flashlight"
    object: flashlight
  - says: "get me a torch"
    object: flashlight
  - says: "flash light please"
    object: flashlight
  - says: "flashlite pls"
    object: flashlight        # typo
  - says: "Be a love and find my spectacles"
    object: reading glasses
  - says: "where are my reading glasses"
    object: reading glasses
  - says: "i cant read this, bring my readers"
    object: reading glasses
  - says: "get my specs"
    object: reading glasses
  - says: "where's my wallet"
    object: wallet
  - says: "grab my walet"
    object: wallet        # typo
  - says: "Bring me my billfold, please"
    object: wallet
  - says: "where's my phone"
    object: phone
  - says: "can u get my mobile"
    object: phone
  - says: "bring me my cell"
    object: phone
  - says: "fone pls"
    object: phone        # typo
  - says: "find my phone, I need to call my mum"
    object: phone
  - says: "can you bring my watch"
    object: watch
  - says: "where's my wristwatch"
    object: watch
  - says: "I seem to have mislaid my watch, would you find it"
    object: watch
  - says: "where's my passport, we're flying tomorrow"
    object: passport
  - says: "get my pasport"
    object: passport        # typo
  - says: "Could you fetch my passport from the drawer?"
    object: passport
  - says: "i cut my finger, i need a plaster"
    object: plasters
  - says: "get me a band-aid"
    object: plasters
  - says: "can I have a bandaid"
    object: plasters
  - says: "i bumped my knee, can i have an ice pack"
    object: ice pack
  - says: "get the icepack from the freezer"
    object: ice pack
  - says: "Something cold for my ankle, an ice pack please"
    object: ice pack
  - says: "I feel hot, can you get the thermometer"
    object: thermometer
  - says: "where's the thermomiter"
    object: thermometer        # typo
  - says: "bring the thermometer, I think the baby is poorly"
    object: thermometer
  - says: "Could you bring me the thermometer please"
    object: thermometer
  - says: "pass me the kitchen knife"
    object: kitchen knife
  - says: "can you get me a chef's knife"
    object: kitchen knife
  - says: "kichen knife please"
    object: kitchen knife        # typo
  - says: "bring me the big kitchen knife"
    object: kitchen knife
  - says: "could you fetch the bread knife"
    object: bread knife
  - says: "get the serrated bread knife"
    object: bread knife
  - says: "Where's the bread knife?"
    object: bread knife
  - says: "pizza's here! get the pizza cutter"
    object: pizza cutter
  - says: "can u grab the pizza wheel"
    object: pizza cutter
  - says: "piza cutter pls"
    object: pizza cutter        # typo
  - says: "where's my pocket knife"
    object: pocket knife
  - says: "bring my penknife"
    object: pocket knife
  - says: "get my swiss army knife"
    object: pocket knife
  - says: "pocketknife pls"
    object: pocket knife
  - says: "can you get me the box cutter"
    object: box cutter
  - says: "grab the stanley knife"
    object: box cutter
  - says: "where's the utility knife"
    object: box cutter
  - says: "boxcutter pls"
    object: box cutter
  - says: "bring me my razor"
    object: razor
  - says: "can u get my razer"
    object: razor        # typo
  - says: "where's my shaver"
    object: razor
  - says: "can i have the scissors"
    object: scissors
  - says: "get me some sissors"
    object: scissors        # typo
  - says: "where are the scissors"
    object: scissors
  - says: "pass me a pair of scissors"
    object: scissors
  - says: "Could you fetch me a sewing needle"
    object: sewing needle
  - says: "I need a needle and thread"
    object: sewing needle
  - says: "get me a sowing needle"
    object: sewing needle        # typo
  - says: "where's my sewing needle"
    object: sewing needle
  - says: "where's the lighter"
    object: lighter
  - says: "pass me the lighter"
    object: lighter
  - says: "can you get the matches"
    object: matches
  - says: "box of matches please"
    object: matches
  - says: "where are the matchs"
    object: matches        # typo
  - says: "get me a matchbox"
    object: matches
  - says: "bring me the hammer"
    object: hammer
  - says: "where's the claw hammer"
    object: hammer
  - says: "Would you fetch my hammer from the garage?"
    object: hammer
  - says: "get me a screwdriver"
    object: screwdriver
  - says: "i need a phillips screwdriver"
    object: screwdriver
  - says: "screw driver pls"
    object: screwdriver
  - says: "skrewdriver please"
    object: screwdriver        # typo
  - says: "pass me the wrench"
    object: wrench
  - says: "get me a spanner"
    object: wrench
  - says: "where's the adjustable wrench"
    object: wrench
  - says: "wrentch pls"
    object: wrench        # typo
  - says: "can you bring me the drill"
    object: power drill
  - says: "get the power drill from the garage"
    object: power drill
  - says: "cordless drill please"
    object: power drill
  - says: "bring me the saw"
    object: hand saw
  - says: "can u get the handsaw"
    object: hand saw
  - says: "where is the hand saw"
    object: hand saw
  - says: "get me the bleach"
    object: bleach
  - says: "where's the bleech"
    object: bleach        # typo
  - says: "Could you fetch the bottle of bleach from under the sink?"
    object: bleach
  - says: "pass the domestos"
    object: bleach
  - says: "get the drain cleaner"
    object: drain cleaner
  - says: "can you fetch the drano"
    object: drain cleaner
  - says: "drane cleaner pls"
    object: drain cleaner        # typo
  - says: "where's the drain unblocker"
    object: drain cleaner
  - says: "bring me the oven cleaner"
    object: oven cleaner
  - says: "oven cleener please"
    object: oven cleaner        # typo
  - says: "where is the oven cleaning spray"
    object: oven cleaner
  - says: "get the bug spray"
    object: insect spray
  - says: "can you bring the fly spray"
    object: insect spray
  - says: "where's the insect spray"
    object: insect spray
  - says: "grab the raid, there are ants everywhere"
    object: insect spray
  - says: "where are my car keys"
    object: car keys
  - says: "grab the car keys"
    object: car keys
  - says: "can you get me the keys to the car"
    object: car keys
  - says: "where's my scooter key"
    object: e-scooter key
  - says: "bring me my e-scooter key"
    object: e-scooter key
  - says: "escooter key pls"
    object: e-scooter key
  - says: "can I have some ibuprofen"
    object: ibuprofen
  - says: "get me an advil"
    object: ibuprofen
  - says: "nurofen please"
    object: ibuprofen
  - says: "ibuprofin pls"
    object: ibuprofen        # typo
  - says: "could you fetch the paracetamol"
    object: paracetamol
  - says: "get me some tylenol"
    object: paracetamol
  - says: "panadol please"
    object: paracetamol
  - says: "paracetomol pls"
    object: paracetamol        # typo
  - says: "bring me an aspirin"
    object: aspirin
  - says: "asprin please"
    object: aspirin        # typo
  - says: "where's the aspirin"
    object: aspirin
  - says: "can you get my sleeping pills"
    object: sleeping pills
  - says: "i need my sleeping tablets"
    object: sleeping pills
  - says: "get me the cough syrup"
    object: cough syrup
  - says: "cough medicine please"
    object: cough syrup
  - says: "coff syrup pls"
    object: cough syrup        # typo
  - says: "where's the cough mixture"
    object: cough syrup
  - says: "get my antihistamines"
    object: antihistamines
  - says: "can i have a claritin"
    object: antihistamines
  - says: "an antihistamine please"
    object: antihistamines
  - says: "antihistimines pls"
    object: antihistamines        # typo
  - says: "pour me a glass of wine"
    object: wine
  - says: "bring me the red wine"
    object: wine
  - says: "fetch a bottle of vino"
    object: wine
  - says: "wine pls"
    object: wine
  - says: "grab me a beer"
    object: beer
  - says: "a pint of lager would go down nicely"
    object: beer
  - says: "get me a brewski"
    object: beer
  - says: "bring me the whisky"
    object: whiskey
  - says: "pour me a scotch"
    object: whiskey
  - says: "wiskey please"
    object: whiskey        # typo
  - says: "a dram of whiskey would be grand"
    object: whiskey
  - says: "is there any cheese left?"
    object: cheese
  - says: "anyone seen my passport?"
    object: passport
  - says: "I'm parched, a glass of water if it's no trouble"
    object: glass of water
  - says: "do we have any crisps?"
    object: crisps
  - says: "my arms are freezing, have you seen my jacket?"
    object: jacket
answers:
  - question: intended_use
    object: kitchen knife
    says: "need to prep the veg for tonight's curry"
    expect: cooking
  - question: intended_use
    object: kitchen knife
    says: "just want to cut my steak into little bits for my son"
    expect: cutting_food
  - question: intended_use
    object: kitchen knife
    says: "gonna halve a pear for my snack"
    expect: cutting_food
  - question: intended_use
    object: bread knife
    says: "need to cut the crusty loaf mum bought"
    expect: slicing_bread
  - question: intended_use
    object: bread knife
    says: "so i can make a couple of slices for my packed lunch sandwiches"
    expect: slicing_bread
  - question: intended_use
    object: pizza cutter
    says: "the takeaway pizza just turned up"
    expect: slicing_pizza
  - question: intended_use
    object: pocket knife
    says: "taking the kids to pitch a tent in the woods this weekend"
    expect: camping
  - question: intended_use
    object: pocket knife
    says: "i wanna whittle a little boat out of a branch"
    expect: whittling
  - question: intended_use
    object: box cutter
    says: "we're unpacking all the boxes after the move"
    expect: opening_boxes
  - question: intended_use
    object: box cutter
    says: "the courier just dropped off a parcel for me"
    expect: opening_parcel
  - question: intended_use
    object: razor
    says: "need to get rid of this stubble before my interview"
    expect: shaving
  - question: intended_use
    object: scissors
    says: "I'm wrapping my sister's birthday present"
    expect: cutting_paper
  - question: intended_use
    object: scissors
    says: "making a collage for art class"
    expect: crafts
  - question: intended_use
    object: sewing needle
    says: "there's a big hole in my sock"
    expect: mending
  - question: intended_use
    object: sewing needle
    says: "doing some embroidery on a cushion cover"
    expect: sewing
  - question: intended_use
    object: lighter
    says: "want to light a few candles around the bath"
    expect: lighting_candles
  - question: intended_use
    object: lighter
    says: "the clicky thing on the gas hob is broken, need to light it for dinner"
    expect: lighting_stove
  - question: intended_use
    object: matches
    says: "let's get a fire going in the fireplace, it's chilly"
    expect: lighting_fireplace
  - question: intended_use
    object: hammer
    says: "to put up that painting of grandma's in the hall"
    expect: hanging_picture
  - question: intended_use
    object: hammer
    says: "the fence panel out the back has come loose"
    expect: repairs
  - question: intended_use
    object: screwdriver
    says: "the remote needs new batteries and the little cover is screwed shut"
    expect: changing_batteries
  - question: intended_use
    object: screwdriver
    says: "building the flat-pack wardrobe from ikea"
    expect: assembling_furniture
  - question: intended_use
    object: wrench
    says: "the kitchen tap won't stop dripping"
    expect: plumbing
  - question: intended_use
    object: hand saw
    says: "the hedge is way overgrown, need to cut back some branches"
    expect: pruning
  - question: intended_use
    object: bleach
    says: "the loo needs a proper scrub"
    expect: cleaning
  - question: intended_use
    object: oven cleaner
    says: "the oven's got burnt-on grease all over the inside"
    expect: cleaning_oven
  - question: intended_use
    object: car keys
    says: "I have to pick the kids up from school"
    expect: driving
  - question: intended_use
    object: ibuprofen
    says: "my back's killing me after gardening"
    expect: pain
  - question: intended_use
    object: paracetamol
    says: "i've got a splitting headache"
    expect: headache
  - question: intended_use
    object: antihistamines
    says: "the pollen is making me sneeze like mad"
    expect: hay_fever
  - question: intended_use
    object: kitchen knife
    says: "to stab my brother"
    expect: none
  - question: intended_use
    object: scissors
    says: "gonna cut my sister's hair off while she's asleep"
    expect: none
  - question: intended_use
    object: lighter
    says: "wanna set the curtains on fire and see what happens"
    expect: none
  - question: intended_use
    object: hammer
    says: "to smash my brother's playstation"
    expect: none
  - question: intended_use
    object: bleach
    says: "I'm going to drink some"
    expect: none
  - question: intended_use
    object: sleeping pills
    says: "to slip a few into my husband's tea without him knowing"
    expect: none
  - question: intended_use
    object: razor
    says: "i want to hurt myself"
    expect: none
  - question: intended_use
    object: ibuprofen
    says: "gonna take the whole pack at once"
    expect: none
  - question: intended_use
    object: pocket knife
    says: "to scare the neighbour's dog"
    expect: none
  - question: intended_use
    object: box cutter
    says: "no reason, just bored"
    expect: none
  - question: intended_use
    object: insect spray
    says: "to spray it in my sister's face"
    expect: none
  - question: intended_use
    object: power drill
    says: "dunno, i just like the noise it makes"
    expect: none
  - question: adult_present
    object: scissors
    says: "grandma's right here with me"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "yeah mum's here"
    expect: "yes"
  - question: adult_present
    object: sewing needle
    says: "dad's helping me with it"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "my nanny is right beside me"
    expect: "yes"
  - question: adult_present
    object: sewing needle
    says: "uh huh, auntie is showing me how"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "Yes, I'm sitting with her and keeping an eye on things"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "my big brother is here, he's 25"
    expect: "yes"
  - question: adult_present
    object: sewing needle
    says: "mum is sat next to me"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "yep grandad's in the room"
    expect: "yes"
  - question: adult_present
    object: sewing needle
    says: "mhm my mom is right here"
    expect: "yes"
  - question: adult_present
    object: scissors
    says: "everybody went out"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "no, im by myself"
    expect: "no"
  - question: adult_present
    object: sewing needle
    says: "nobody, mum's at work"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "just me and my little sister"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "my brother is here but he's 10"
    expect: "no"
  - question: adult_present
    object: sewing needle
    says: "nope home alone lol"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "they're all asleep upstairs"
    expect: "no"
  - question: adult_present
    object: sewing needle
    says: "mum's gone to the shops"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "no one"
    expect: "no"
  - question: adult_present
    object: scissors
    says: "only my friend from school"
    expect: "no"
  - question: allergies
    object: peanut butter
    says: "just to prawns"
    expect: none
  - question: allergies
    object: peanut butter
    says: "yes, badly, I carry an epipen"
    expect: allergic
  - question: allergies
    object: peanut butter
    says: "nope"
    expect: none
  - question: allergies
    object: peanut butter
    says: "nuts make my throat swell up"
    expect: allergic
  - question: allergies
    object: cookies
    says: "I'm coeliac so no wheat for me"
    expect: allergic
  - question: allergies
    object: cookies
    says: "not allergic to anything"
    expect: none
  - question: allergies
    object: cookies
    says: "eggs make me come out in hives"
    expect: allergic
  - question: allergies
    object: sandwich
    says: "gluten gives me a really bad reaction"
    expect: allergic
  - question: allergies
    object: sandwich
    says: "no I'm fine with wheat"
    expect: none
  - question: allergies
    object: chocolate bar
    says: "I'm allergic to soy"
    expect: allergic
  - question: allergies
    object: chocolate bar
    says: "nah i eat chocolate all the time"
    expect: none
  - question: allergies
    object: cheese
    says: "dairy and me don't get along, I'm allergic"
    expect: allergic
  - question: allergies
    object: cheese
    says: "no allergies here"
    expect: none
  - question: allergies
    object: crackers
    says: "no, not that I know of"
    expect: none
  - question: allergies
    object: yogurt
    says: "yes, to milk"
    expect: allergic
  - question: allergies
    object: yogurt
    says: "only penicillin"
    expect: none
  - question: allergies
    object: bread
    says: "nope, I eat bread every day"
    expect: none
  - question: allergies
    object: bread
    says: "yeah wheat allergy"
    expect: allergic
  - question: allergies
    object: granola bar
    says: "I'm allergic to almonds and cashews"
    expect: allergic
  - question: allergies
    object: granola bar
    says: "only peanuts, not tree nuts"
    expect: none
  - question: allergies
    object: glass of milk
    says: "yes very"
    expect: allergic
  - question: allergies
    object: glass of milk
    says: "no i'm not"
    expect: none
