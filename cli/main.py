def app():
    print("hello")
