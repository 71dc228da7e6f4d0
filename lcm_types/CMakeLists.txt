# LCM message types
