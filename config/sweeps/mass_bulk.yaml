# Load mass against effective bulk modulus, the two parameters that set the hydraulic natural
# frequency (docs/model.md): a 5 x 5 grid of factors on the nominal plant, casc-lugre.
# Run: nhms-sweep config/sweeps/mass_bulk.yaml --csv mass_bulk.csv --plot mass_bulk/
controllers: [casc-lugre]
scenarios: [paper]
grid:
  mass: {factor: [0.5, 1, 2, 3, 4]}
  bulk_modulus: {factor: [0.5, 0.75, 1, 1.25, 1.5]}
