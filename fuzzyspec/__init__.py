"""fuzzyspec"""
