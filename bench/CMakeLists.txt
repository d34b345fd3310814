# bench: see the component README
